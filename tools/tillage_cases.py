"""Scenario variants run headless, one folder each: the shared machinery of validate.py and
accuracy.py.

A case is a scenario of config/scenarios, one of its profiles, and overrides: `set` (dotted
scenario keys, applied over the profile) and `implement` (dotted keys of the implement's
parameter file in config/implements; the URDF and meshes are regenerated into the case folder
with tillage_implement_gen, which refuses values outside the papers' ranges). Both are resolved by
the C++ loaders (`--print-resolved`), so a case reads exactly what the loader would: one override
rule (src/config/overrides.h), not a second one here. Each case folder
holds scenario.yaml (self-contained: absolute file names), particles.csv (the final state, for
looking at a result afterwards), case.json (the scenario and implement
parameters it ran with, and the build that ran it) and, once run, tillage_run's metrics.json. A
case whose metrics.json was made from the same scenario and implement parameters by the same
build (the bytes of tillage_run, tillage_implement_gen and the tillage libraries) is not run
again; any rebuild that changes those runs it again. The stamp names files the way the record
does (see portable): the same case prepared in another checkout, or with its runs folder
elsewhere, has the same stamp.

The record (docs/runs/<tool>/, in git) keeps each finished case's case.json, metrics.json and
scenario.yaml - what the reports read - so a new checkout regenerates the pages without running
anything, and a case whose recorded stamp matches (same scenario, implement and build) is restored
from the record - its own tool's, or the other tool's - instead of run again. The record holds no
path of the machine that made it: a file in the repository is named from the repository's root
(config/machine/tractor.yaml), one the case generated from its folder (urdf/in_situ_plough.urdf).
"""
import hashlib
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import yaml

from atomic_write import replace_atomically, save_figure_atomically, write_atomically  # noqa: F401 (the tools' one writer)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The checkout's build, also when this file is reached through the package view (catkin_ws/src/tillage_sim).
BIN = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), "catkin_ws", "devel", "lib", "tillage_sim")
RECORD = os.path.join(ROOT, "docs", "runs")
RECORD_FILES = ("case.json", "metrics.json", "scenario.yaml")


class CaseError(Exception):
    pass


def yaml_value(value):
    """value as the YAML text of a --set KEY=VALUE (flow style: one line, types kept)."""
    text = yaml.safe_dump(value, default_flow_style=True, sort_keys=False, width=1 << 30).strip()
    return text[:-len("\n...")].strip() if text.endswith("\n...") else text


def resolved(program, path, sets, *options):
    """The YAML tree `program` (tillage_run or tillage_implement_gen) reads from path with the dotted
    overrides `sets` ({key: value}, in order) set over it: the one override rule, applied by the C++
    loader (--print-resolved), which refuses what a run would refuse."""
    cmd = [os.path.join(BIN, program), path, "--print-resolved", *options]
    for k, v in (sets or {}).items():
        cmd += ["--set", f"{k}={yaml_value(v)}"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise CaseError(f"{os.path.relpath(path, ROOT)}: refused ({program} exit {r.returncode}): {r.stderr.strip()}")
    return yaml.safe_load(r.stdout)


def scenario_tree(scenario, profile, sets=None):
    """The scenario a case runs: its profile merged and `sets` set over it, as tillage_run reads it,
    with the machine's file names absolute."""
    path = os.path.join(ROOT, "config", "scenarios", scenario + ".yaml")
    if not os.path.exists(path):
        raise CaseError(f"no scenario '{scenario}' ({path})")
    return resolved("tillage_run", path, sets, "--profile", profile or "default")


def generate_implement(tree, overrides, case_dir):
    urdf = tree["machine"]["implement"]
    name = os.path.splitext(os.path.basename(urdf))[0]
    params = resolved("tillage_implement_gen", os.path.join(ROOT, "config", "implements", name + ".yaml"), overrides)
    os.makedirs(os.path.join(case_dir, "implement"), exist_ok=True)
    out_params = os.path.join(case_dir, "implement", name + ".yaml")
    write_atomically(out_params, yaml.safe_dump(params, sort_keys=False))
    gen = subprocess.run([os.path.join(BIN, "tillage_implement_gen"), out_params, "--out", os.path.join(case_dir, "urdf")],
                         capture_output=True, text=True)
    if gen.returncode != 0:
        raise CaseError(f"{case_dir}: implement overrides {overrides} refused: {gen.stderr.strip()}")
    tree["machine"]["implement"] = os.path.join(case_dir, "urdf", name + ".urdf")


SPEC_KEYS = {"scenario", "profile", "set", "implement"}  # what prepare_case reads of a spec


def prepare_case(case_dir, spec):
    """spec: {scenario, profile, set: {...}, implement: {...}}. Writes scenario.yaml and case.json."""
    case_dir = os.path.abspath(case_dir)
    os.makedirs(case_dir, exist_ok=True)
    tree = scenario_tree(spec["scenario"], spec.get("profile", "default"), spec.get("set"))
    if spec.get("implement"):
        generate_implement(tree, spec["implement"], case_dir)
    with open(os.path.join(case_dir, "scenario.yaml"), "w") as f:
        yaml.safe_dump(tree, f, sort_keys=False)
    return case_dir


_build = None


def build_id():
    """sha256 of the programs and libraries a case runs: a result from another build is stale."""
    global _build
    if _build is None:
        lib = os.path.dirname(BIN)
        files = [os.path.join(BIN, "tillage_run"), os.path.join(BIN, "tillage_implement_gen")]
        files += sorted(os.path.join(lib, f) for f in os.listdir(lib) if f.startswith("libtillage_") and f.endswith(".so"))
        h = hashlib.sha256()
        for path in files:
            with open(path, "rb") as f:
                h.update(f.read())
        _build = h.hexdigest()[:16]
    return _build


def portable(text, case_dir):
    """The text of a case file with the machine's folders taken out of its file names: a file in the
    case folder named from that folder, any other file in the repository from its root. The case's
    own scenario.yaml keeps absolute names (tillage_run reads it from wherever the case is); its stamp
    and its copy in the record are in this form."""
    return text.replace(os.path.abspath(case_dir) + os.sep, "").replace(ROOT + os.sep, "")


MESH_NAME = re.compile(r'filename="package://tillage_sim/([^"]+)"')


def named_files(case_dir):
    """The files outside the case folder that its scenario names by path (a URDF of the repository,
    the tractor), and the meshes such a URDF names (package://tillage_sim/ is the folder above the
    URDF's, as tillage_run resolves it). A case's own regenerated URDF and meshes are left out: they
    follow from its implement parameters and the build."""
    def strings(node):
        if isinstance(node, dict):
            for v in node.values():
                yield from strings(v)
        elif isinstance(node, list):
            for v in node:
                yield from strings(v)
        elif isinstance(node, str):
            yield node

    inside = os.path.abspath(case_dir) + os.sep
    found = set()
    for name in strings(load_yaml(os.path.join(case_dir, "scenario.yaml"))):
        if not (os.path.isabs(name) and os.path.isfile(name)):
            continue
        found.add(name)
        if name.endswith(".urdf"):
            with open(name) as f:
                package_root = os.path.dirname(os.path.dirname(name))
                found.update(os.path.join(package_root, m) for m in MESH_NAME.findall(f.read()))
    return sorted(n for n in found if not os.path.abspath(n).startswith(inside))


def file_digest(path):
    """A file's sha256, or None for a missing file (the run then fails and says so)."""
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except FileNotFoundError:
        return None


def case_key(case_dir):
    """What the case runs with: the written scenario, the implement parameters, the bytes of the
    files the scenario names by path, the build. Not the spec that wrote them: a profile renamed, or
    a `set` that repeats a profile's value, runs the same case, and its result stands."""
    files = ["scenario.yaml"]
    implement_dir = os.path.join(case_dir, "implement")
    if os.path.isdir(implement_dir):
        files += [os.path.join("implement", f) for f in sorted(os.listdir(implement_dir))]
    texts = {}
    for rel in files:
        with open(os.path.join(case_dir, rel)) as f:
            texts[rel] = portable(f.read(), case_dir)
    named = {portable(n, case_dir): file_digest(n) for n in named_files(case_dir)}
    return json.dumps({"files": texts, "named": named, "build": build_id()}, sort_keys=True)


def copy_case_files(src_dir, dst_dir, names):
    """Copies the named files, each under a temporary name; the old stamp goes first and the new
    one last, so an interrupted copy leaves no stamp beside a metrics.json it does not describe. A
    scenario.yaml is copied in its portable form (the record's)."""
    os.makedirs(dst_dir, exist_ok=True)
    if os.path.exists(os.path.join(dst_dir, "case.json")):
        os.remove(os.path.join(dst_dir, "case.json"))
    for name in sorted(names, key=lambda n: n == "case.json"):
        if name == "scenario.yaml":
            with open(os.path.join(src_dir, name)) as f:
                write_atomically(os.path.join(dst_dir, name), portable(f.read(), src_dir))
        else:
            source = os.path.join(src_dir, name)
            replace_atomically(os.path.join(dst_dir, name), lambda partial: shutil.copyfile(source, partial))


def in_record(record, *parts):
    """A case's folder in the record, or None when runs are not recorded (--record '')."""
    return os.path.join(record, *parts) if record else None


def refuse_unknown_keys(mapping, allowed, where):
    """Both tools' config checks: a misspelt key is an error that names it, its place and the keys
    allowed there, not a setting silently dropped."""
    unknown = sorted(set(mapping or {}) - allowed)
    if unknown:
        raise ValueError(f"{where}: unknown key {unknown[0]!r} (allowed: {', '.join(sorted(allowed))})")


def select_only(cases, only, names, what):
    """The cases that --only names, in their order; names(case) is the set of names that select one
    (a run id; a scenario and its scenario/level). A name that selects nothing is refused with the
    list of those that would: a typo must not run nothing and report success."""
    if not only:
        return list(cases)
    known = set()
    for case in cases:
        known |= names(case)
    unknown = [o for o in only if o not in known]
    if unknown:
        raise CaseError(f"--only {' '.join(unknown)}: not {what} (one of: {', '.join(sorted(known))})")
    wanted = set(only)
    return [case for case in cases if names(case) & wanted]


def build_of(run_dir):
    """The build stamped in a run's case.json, or None (no stamp)."""
    try:
        with open(os.path.join(run_dir, "case.json")) as f:
            return json.load(f).get("build")
    except (OSError, ValueError, AttributeError):
        return None


def builds_line(named_dirs):
    """A sentence naming the build that made each run ((name, folder) pairs; folders without a
    metrics.json are left out), runs grouped by build in the order given; '' when none has run. A page
    may mix builds (a rebuild leaves the record's runs as they were until they run again), and its
    reader must see which numbers came from which code."""
    groups = {}
    for name, d in named_dirs:
        if os.path.exists(os.path.join(d, "metrics.json")):
            groups.setdefault(build_of(d), []).append(name)
    if not groups:
        return ""
    if len(groups) == 1:
        build, names = next(iter(groups.items()))
        if build is None:
            return f"No run here carries a build stamp (case.json) ({len(names)} runs)."
        return f"Every run here ({len(names)}) is from build `{build}` (case.json)."
    parts = [f"`{b}`: {', '.join(n)}" if b else f"no stamp: {', '.join(n)}" for b, n in groups.items()]
    return ("Runs from more than one build (case.json; the run step runs again every case not from the current "
            "build): " + "; ".join(parts) + ".")


def stamp_matches(case_dir, key):
    """A finished case (its metrics.json) whose stamp is key."""
    return os.path.exists(os.path.join(case_dir, "metrics.json")) and stamp_matches_file(os.path.join(case_dir, "case.json"), key)


def stamp_matches_file(path, key):
    try:
        with open(path) as f:
            return f.read() == key
    except OSError:
        return False


def recorded_case(key):
    """A folder under RECORD (every tool's record) whose stamp is key, or None. The validation's
    headline runs are the accuracy ladders' standard levels: one run serves both pages."""
    if not os.path.isdir(RECORD):
        return None
    for d, _, files in sorted(os.walk(RECORD)):
        if "case.json" in files and stamp_matches(d, key):
            return d
    return None


CHECKPOINT_FILE = "checkpoint.tsckpt"  # tillage_run's, in its --checkpoint-dir
CHECKPOINT_EVERY_S = 600                # wall-clock seconds: a killed case loses at most this much


REFUSED_INPUT = 3  # tillage_run's exit status for an input it refuses (with --resume: the checkpoint or what it names)


class Interrupted(KeyboardInterrupt):
    """SIGTERM to the tool: handled as Ctrl-C is (tillage_run told, its checkpoint awaited)."""


def checkpoint_dir(case_dir):
    """Where a case's run keeps its checkpoint (tillage_run's --checkpoint-dir) and its stamp."""
    return os.path.join(case_dir, "checkpoint")


def checkpoint_stamp(case_dir, key):
    """A checkpoint belongs to one case of one build in one folder: tillage_run's checkpoint names the
    scenario file and the output folder by where they were, so a moved folder runs anew."""
    return key + "\n" + os.path.abspath(case_dir)


def run_command(case_dir, key, bed_cache, threads, fresh=False):
    """tillage_run's command for the case, and whether it resumes: a case stopped part-way (interrupted,
    killed, the machine gone) left a checkpoint in case_dir/checkpoint, stamped with the case's key
    and folder when it began; the same case of the same build continues from it (tillage_run's resume
    gives the uninterrupted run's results bit for bit), any other checkpoint is removed and the case
    runs anew (and so with fresh=True)."""
    ck_dir = checkpoint_dir(case_dir)
    ck_stamp = os.path.join(ck_dir, "case.json")
    run = os.path.join(BIN, "tillage_run")
    outputs = ["--bed-cache", bed_cache, "--quiet", "--particles", "--checkpoint-every", str(CHECKPOINT_EVERY_S)]
    stamp = checkpoint_stamp(case_dir, key)
    if not fresh and os.path.exists(os.path.join(ck_dir, CHECKPOINT_FILE)) and stamp_matches_file(ck_stamp, stamp):
        return [run, "--resume", ck_dir, "--out", case_dir, *outputs], True
    shutil.rmtree(ck_dir, ignore_errors=True)
    os.makedirs(ck_dir)
    write_atomically(ck_stamp, stamp)
    return [run, os.path.join(case_dir, "scenario.yaml"), "--out", case_dir, "--threads", str(threads),
            "--checkpoint-dir", ck_dir, *outputs], False


def run_tillage(cmd):
    """Runs tillage_run: (exit status, what it said, the interrupt or None). When the tool is interrupted
    (Ctrl-C, or SIGTERM) it tells tillage_run the same and waits for it to write its checkpoint and
    exit; the caller lets the interrupt go on once the case's state is kept."""
    def on_term(signum, frame):
        raise Interrupted()
    try:
        previous = signal.signal(signal.SIGTERM, on_term)
    except ValueError:  # not the main thread: SIGTERM keeps its handler
        previous = None
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    interrupt = None
    try:
        _, err = proc.communicate()
    except KeyboardInterrupt as e:
        interrupt = e
        proc.send_signal(signal.SIGTERM if isinstance(e, Interrupted) else signal.SIGINT)
        try:
            _, err = proc.communicate(timeout=300)
        except subprocess.TimeoutExpired:
            proc.kill()
            _, err = proc.communicate()
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    return proc.returncode, err, interrupt


def run_case(case_dir, spec, bed_cache, record_dir=None, threads=2, log=sys.stdout):
    """Runs the case unless its metrics.json - in case_dir, in record_dir, or, when runs are recorded,
    in any tool's record (restored from there) - is from the same scenario, implement and build. A
    finished case is copied into record_dir. Returns the metrics."""
    case_dir = os.path.abspath(case_dir)
    metrics_path = os.path.join(case_dir, "metrics.json")
    stamp_path = os.path.join(case_dir, "case.json")
    prepare_case(case_dir, spec)
    key = case_key(case_dir)
    if not stamp_matches(case_dir, key):
        for stale in (metrics_path, stamp_path):
            if os.path.exists(stale):
                os.remove(stale)
        source = record_dir and (record_dir if stamp_matches(record_dir, key) else recorded_case(key))
        if source:
            copy_case_files(source, case_dir, ("metrics.json", "case.json"))
            print(f"  {os.path.basename(case_dir)}: from the record ({source})", file=log, flush=True)
    interrupt = None
    if not stamp_matches(case_dir, key):
        start = time.time()
        cmd, resumed = run_command(case_dir, key, bed_cache, threads)
        code, err, interrupt = run_tillage(cmd)
        if resumed and code == REFUSED_INPUT and not interrupt:
            print(f"  {os.path.basename(case_dir)}: its checkpoint was refused ({err.strip()}); it runs anew", file=log, flush=True)
            cmd, resumed = run_command(case_dir, key, bed_cache, threads, fresh=True)
            code, err, interrupt = run_tillage(cmd)
        if code != 0:
            kept = os.path.exists(os.path.join(checkpoint_dir(case_dir), CHECKPOINT_FILE))
            said = f"{case_dir}: tillage_run " + ("stopped" if interrupt else "failed") + f" ({code}): {err.strip()}" + (
                "; its checkpoint is kept, and the next run of this case resumes from it" if kept else "")
            if interrupt:
                print(said, file=sys.stderr, flush=True)
                raise interrupt
            raise CaseError(said)
        write_atomically(stamp_path, key)  # finished before the interrupt took effect: kept as finished
        print(f"  {os.path.basename(case_dir)}: {time.time() - start:.0f} s" + (" (resumed from its checkpoint)" if resumed else ""),
              file=log, flush=True)
    shutil.rmtree(checkpoint_dir(case_dir), ignore_errors=True)  # finished: nothing is left to resume
    if record_dir and not stamp_matches(record_dir, key):
        copy_case_files(case_dir, record_dir, RECORD_FILES)
    if interrupt:
        raise interrupt
    return load_metrics(case_dir)


def run_cases(tool, cases, runs, bed_cache, record, what):
    """Runs each (path parts, spec) of cases into runs/<parts> (recorded in record/<parts>); a case
    that fails is reported and the others still run. Returns the exit code: 1 if any failed."""
    failed = []
    for parts, spec in cases:
        try:
            run_case(os.path.join(runs, *parts), spec, bed_cache, record_dir=in_record(record, *parts))
        except CaseError as e:
            print(f"{tool}: {e}", file=sys.stderr)
            failed.append("/".join(parts))
    if failed:
        print(f"{tool}: {len(failed)} {what} failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


def load_metrics(case_dir):
    """metrics.json's metrics (null, i.e. not a number, read as NaN). A metric read at several azimuths
    (`<metric>_azimuth_<i>`: the repose heap's flanks) with no error of its own takes the standard
    error of their mean, as a surface metric takes the scatter between its stations."""
    with open(os.path.join(case_dir, "metrics.json")) as f:
        m = {k: (float("nan") if v is None else v) for k, v in json.load(f)["metrics"].items()}
    for k in [k for k in m if f"{k}_azimuth_1" in m and sem_key(k) not in m]:
        at = []
        while f"{k}_azimuth_{len(at) + 1}" in m:
            at.append(m[f"{k}_azimuth_{len(at) + 1}"])
        if len(at) >= 2 and all(math.isfinite(v) for v in at):
            m[sem_key(k)] = sample_std(at) / math.sqrt(len(at))
    return m


def pooled_metrics(fillings):
    """One run's metrics from several fillings of it (the same scene on other particle seeds): a
    metric read at azimuths pools every filling's readings - mean, `_sem` (their sample standard
    deviation over the root of their number) and `_readings` - as seed 000 reads 3 azimuths of 5 heaps;
    any other metric is the fillings' mean (a 0/1 flag is then 1 only if every filling has it)."""
    keys = [k for k in fillings[0] if all(k in f for f in fillings)]
    pooled = {}
    for k in keys:
        per_filling = [[f[f"{k}_azimuth_{i}"] for i in range(1, 1000) if f"{k}_azimuth_{i}" in f] for f in fillings]
        readings = [r for rs in per_filling for r in rs]
        if readings and not all(per_filling):  # a filling with no heap to read: no pooled angle
            pooled[k] = float("nan")
        elif readings:
            pooled[k] = sum(readings) / len(readings)
            pooled[sem_key(k)] = sample_std(readings) / math.sqrt(len(readings))
            pooled[f"{k}_readings"] = float(len(readings))
    for k in keys:
        if k not in pooled:
            pooled[k] = sum(f[k] for f in fillings) / len(fillings)
    pooled["fillings"] = float(len(fillings))
    return pooled


def sample_std(v):
    return math.sqrt(sum((x - sum(v) / len(v)) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")


def sem_key(metric):
    """Where a run stores the statistical error of `metric` (a trailing `_mean` dropped)."""
    return (metric[:-len("_mean")] if metric.endswith("_mean") else metric) + "_sem"


def pyplot():
    """matplotlib's pyplot on the file backend, or a CaseError saying how to get it."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise CaseError(f"the figures need matplotlib, which {sys.executable} does not have: run with /usr/bin/python3 "
                        "(apt-get install python3-matplotlib) as the Makefile does, or pass --figures '' for no figures")
    return plt


def load_yaml(path):
    with open(path) as f:
        return yaml.safe_load(f)


def run_report_cli(doc, config, runs, record, both=()):
    """The argument parser the tools share: `run` (--config --runs --record --bed-cache --only) and
    `report` (--config --runs, reading the record by default; each tool adds its outputs). `both`:
    (flag, default) of further options both subcommands take."""
    import argparse
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("run", "report"):
        p = sub.add_parser(name)
        p.add_argument("--config", default=config)
        p.add_argument("--runs", default=runs if name == "run" else record)
        for flag, default in both:
            p.add_argument(flag, default=default)
    sub.choices["run"].add_argument("--record", default=record,
                                    help="where finished cases are kept for the report and restored from ('' for none)")
    sub.choices["run"].add_argument("--bed-cache", default=os.path.join(ROOT, "results", "bed_cache"))
    sub.choices["run"].add_argument("--only", nargs="*")
    return ap, sub.choices["report"]


def run_report_main(tool, args, cmd_run, cmd_report):
    """The tools' one entry: runs the subcommand; a refusal of the config or the record is its
    message on stderr and exit code 2; an interrupt (Ctrl-C, SIGTERM) is a line saying what is kept
    and the shell's code for the signal (130, 143), not a traceback."""
    try:
        return cmd_run(args) if args.cmd == "run" else cmd_report(args)
    except (CaseError, KeyError, ValueError, OSError, yaml.YAMLError) as e:
        print(f"{tool}: {type(e).__name__}: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as e:
        by_term = isinstance(e, Interrupted)
        print(f"{tool}: stopped by {'SIGTERM' if by_term else 'Ctrl-C'}; the finished cases are kept, and a stopped "
              "case resumes from its checkpoint on the next run", file=sys.stderr)
        return 143 if by_term else 130


if __name__ == "__main__":
    # tillage_cases.py prepare DIR SPEC_JSON: writes the case's scenario.yaml (and implement) into
    # DIR without running it - to see what a validation or accuracy case will run.
    # --bin DIR: the build whose loaders resolve the case (default: this checkout's catkin_ws).
    argv = sys.argv[1:]
    if len(argv) == 5 and argv[3] == "--bin":
        BIN = argv[4]
        argv = argv[:3]
    if len(argv) != 3 or argv[0] != "prepare":
        print("usage: tillage_cases.py prepare DIR SPEC_JSON [--bin DIR]  (spec: {scenario, profile, set, implement})",
              file=sys.stderr)
        sys.exit(2)
    try:
        print(os.path.join(prepare_case(argv[1], json.loads(argv[2])), "scenario.yaml"))
    except (CaseError, KeyError, ValueError, OSError) as e:
        print(f"tillage_cases: {e}", file=sys.stderr)
        sys.exit(1)
