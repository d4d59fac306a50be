#!/usr/bin/python3
"""tools/tillage_cases.run_case against its record, with a stand-in tillage_run that counts its
calls (test_reports runs this; exit status 0 = every check held, else the first failed check).

  1. a new case runs once and lands in the record (case.json, metrics.json, scenario.yaml);
  2. with its results folder gone (a new checkout), the same case is restored, not run: 1 call;
  3. the same scenario reached through another profile (standard with quick's particles) is the same
     case: restored, not run;
  4. another tool's case with the same scenario is restored from the first tool's record;
  5. a build with other bytes makes the record stale: the case runs again (2 calls) and the
     record takes the new stamp;
  6. a failed run leaves the record as it was;
  7. the record names no folder of the machine that made it, and the same case prepared in another
     checkout, with its runs folder elsewhere, has the same stamp: restored, not run;
  8. a case stopped part-way keeps its checkpoint, and its next run resumes from it (and removes it);
  9. a checkpoint of another build is not resumed: the case runs anew;
 10. a checkpoint that tillage_run refuses on resume (its inputs changed) is removed and the case runs
     anew in the same call; a checkpoint of the case in another folder is not resumed;
 11. SIGTERM to the tool reaches tillage_run, which writes its checkpoint; the tool stops with the
     interrupt, and the checkpoint is there for the next run;
 12. a finished case keeps no checkpoint, also when it is restored from the record;
 13. the bytes of the files the scenario names by path are part of the case: a changed tractor file
     runs it again, and a shared URDF's meshes are among the files;
 14. the tools' entry turns an interrupt into exit code 143 (SIGTERM) or 130 (Ctrl-C), not a traceback.
"""
import json
import os
import shutil
import signal
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import tillage_cases  # noqa: E402
from checks import check  # noqa: E402

# --bin DIR: the build under test (test_reports passes its own; default: this checkout's catkin_ws).
if len(sys.argv) == 3 and sys.argv[1] == "--bin":
    tillage_cases.BIN = sys.argv[2]

FAKE_RUN = """#!/bin/sh
# tillage_run SCENARIO --out DIR ...: one call more in calls.txt, metrics.json with the call count;
# tillage_run SCENARIO --print-resolved ...: the real one's answer (the cases resolve through it);
# with a file `stop` beside it, a checkpoint in --checkpoint-dir and exit 143, as SIGTERM leaves it;
# tillage_run --resume CK ...: CK in resumed.txt, metrics.json in --out (CK's case folder without it);
# with a file `refuse` beside it, a resume is refused (exit 3, as an input that changed);
# with a file `hang` beside it, it waits for SIGTERM or SIGINT, then writes its checkpoint, exit 143.
case " $* " in *" --print-resolved "*) exec REAL_BIN/tillage_run "$@";; esac
dir=$(dirname "$0")
n=$(( $(cat "$dir/calls.txt" 2>/dev/null || echo 0) + 1 ))
echo $n > "$dir/calls.txt"
[ -e "$dir/fail" ] && exit 3
out=; ck=; resume=
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift;;
    --checkpoint-dir) ck=$2; shift;;
    --resume) resume=$2; ck=$2; out=$(dirname "$2"); echo "$2" > "$dir/resumed.txt"; shift;;
  esac
  shift
done
[ -n "$resume" ] && [ -e "$dir/refuse" ] && { echo "checkpoint refused: the scenario changed" >&2; exit 3; }
if [ -e "$dir/stop" ]; then echo state > "$ck/checkpoint.tsckpt"; exit 143; fi
if [ -e "$dir/hang" ]; then
  trap 'echo state > "$ck/checkpoint.tsckpt"; echo "stopped by a signal" >&2; exit 143' TERM INT
  touch "$dir/hanging"
  while :; do sleep 0.05; done
fi
echo "{\\"metrics\\": {\\"draft_force_N_mean\\": $((100 * n))}}" > "$out/metrics.json"
"""

def main():
    work = tempfile.mkdtemp(prefix="tillage_case_record_")
    try:
        bin_dir = os.path.join(work, "lib", "tillage_sim")
        os.makedirs(bin_dir)
        for name, text in (("tillage_run", FAKE_RUN.replace("REAL_BIN", tillage_cases.BIN)), ("tillage_implement_gen", "#!/bin/sh\n")):
            with open(os.path.join(bin_dir, name), "w") as f:
                f.write(text)
            os.chmod(os.path.join(bin_dir, name), 0o755)
        lib = os.path.join(work, "lib", "libtillage_dem.so")
        with open(lib, "w") as f:
            f.write("build 1")
        tillage_cases.BIN = bin_dir
        tillage_cases.RECORD = os.path.join(work, "record")
        tillage_cases._build = None
        calls = lambda: int(open(os.path.join(bin_dir, "calls.txt")).read())  # noqa: E731
        resumed_from = os.path.join(bin_dir, "resumed.txt")
        resumed = lambda: open(resumed_from).read().strip() if os.path.exists(resumed_from) else "not resumed"  # noqa: E731
        spec = {"scenario": "in_situ_plough", "profile": "quick", "set": {"machine.speed_kmh": 4.0}}
        case, record, beds = (os.path.join(work, d) for d in ("results/plough_quick", "record/plough_quick", "beds"))
        quiet = open(os.devnull, "w")

        def new_build(n):  # the libraries' bytes change, so the build stamp does
            with open(lib, "w") as f:
                f.write(f"build {n}")
            tillage_cases._build = None

        def run_failing(what):  # the case's run fails: CaseError, whose message is returned
            try:
                tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
            except tillage_cases.CaseError as e:
                return str(e)
            check(False, what)

        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        check(calls() == 1 and m["draft_force_N_mean"] == 100, "a new case runs once")
        check(sorted(f for f in os.listdir(record)) == sorted(tillage_cases.RECORD_FILES), "the record holds the three files")

        shutil.rmtree(os.path.join(work, "results"))
        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        check(calls() == 1 and m["draft_force_N_mean"] == 100, "a recorded case is restored, not run")
        check(os.path.exists(os.path.join(case, "metrics.json")), "the restored case has its metrics.json")

        shutil.rmtree(os.path.join(work, "results"))
        plough = tillage_cases.load_yaml(os.path.join(ROOT, "config", "scenarios", "in_situ_plough.yaml"))
        quick_particles = plough["profiles"]["quick"]["particles"]
        renamed = {"scenario": "in_situ_plough", "profile": "standard",
                   "set": {"machine.speed_kmh": 4.0, "particles": quick_particles}}
        m = tillage_cases.run_case(case, renamed, beds, record_dir=record, log=quiet)
        check(calls() == 1 and m["draft_force_N_mean"] == 100, "the same scenario under another profile is restored, not run")

        other_case, other_record = (os.path.join(work, d) for d in ("results/other/optimum", "record/other/optimum"))
        m = tillage_cases.run_case(other_case, spec, beds, record_dir=other_record, log=quiet)
        check(calls() == 1 and m["draft_force_N_mean"] == 100, "another tool's same case is restored from the first's record")
        check(os.path.exists(os.path.join(other_record, "metrics.json")), "and lands in its own record")

        for d, _, files in os.walk(tillage_cases.RECORD):
            for name in files:
                text = open(os.path.join(d, name)).read()
                check(ROOT not in text and work not in text, f"the record's {name} names no folder of this machine")
        # Another checkout (its own copy of the scenarios) with its runs in another folder.
        other_root = os.path.join(work, "checkout2")
        shutil.copytree(os.path.join(ROOT, "config"), os.path.join(other_root, "config"))
        os.symlink(os.path.join(ROOT, "urdf"), os.path.join(other_root, "urdf"))  # the loader opens the machine's files
        tillage_cases.ROOT = other_root
        moved_case = os.path.join(work, "elsewhere", "runs", "plough_quick")
        m = tillage_cases.run_case(moved_case, spec, beds, record_dir=os.path.join(work, "record", "third"), log=quiet)
        check(calls() == 1 and m["draft_force_N_mean"] == 100, "the case from another checkout is restored, not run")
        check(other_root in open(os.path.join(moved_case, "scenario.yaml")).read(),
              "the case's own scenario.yaml names its files where this checkout has them")
        tillage_cases.ROOT = ROOT

        new_build(2)
        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        check(calls() == 2 and m["draft_force_N_mean"] == 200, "another build runs the case again")
        with open(os.path.join(record, "metrics.json")) as f:
            check(json.load(f)["metrics"]["draft_force_N_mean"] == 200, "the record takes the new run")
        stamp = open(os.path.join(record, "case.json")).read()

        new_build(3)
        open(os.path.join(bin_dir, "fail"), "w").close()
        run_failing("a failed run raises CaseError")
        check(open(os.path.join(record, "case.json")).read() == stamp, "a failed run leaves the record's stamp")
        check(not os.path.exists(os.path.join(case, "case.json")), "a failed run leaves no stamp in its folder")
        os.remove(os.path.join(bin_dir, "fail"))

        ck_dir = os.path.join(case, "checkpoint")
        new_build(4)
        open(os.path.join(bin_dir, "stop"), "w").close()
        said = run_failing("a stopped run raises CaseError")
        check("checkpoint is kept" in said, f"the error says the checkpoint is kept: {said}")
        check(os.path.exists(os.path.join(ck_dir, tillage_cases.CHECKPOINT_FILE)), "the stopped case's checkpoint is there")
        os.remove(os.path.join(bin_dir, "stop"))
        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        check(calls() == 5 and m["draft_force_N_mean"] == 500, "the stopped case runs once more")
        check(resumed() == ck_dir, f"resumed from its own checkpoint: {resumed()}")
        check(not os.path.exists(ck_dir), "the finished case's checkpoint is removed")

        def stop_case(n):  # a new build whose run of the case stops part-way, leaving its checkpoint
            new_build(n)
            open(os.path.join(bin_dir, "stop"), "w").close()
            run_failing("a stopped run raises CaseError")
            os.remove(os.path.join(bin_dir, "stop"))
            check(os.path.exists(os.path.join(ck_dir, tillage_cases.CHECKPOINT_FILE)), "the stopped case left its checkpoint")
            if os.path.exists(resumed_from):
                os.remove(resumed_from)

        stop_case(5)  # call 6
        new_build(6)
        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        check(calls() == 7 and m["draft_force_N_mean"] == 700, "the case of the new build runs")
        check(resumed() == "not resumed", "not resumed from the other build's checkpoint")

        stop_case(7)  # call 8
        open(os.path.join(bin_dir, "refuse"), "w").close()
        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        os.remove(os.path.join(bin_dir, "refuse"))
        check(calls() == 10 and m["draft_force_N_mean"] == 1000, f"a refused resume is run anew at once (calls {calls()})")
        check(not os.path.exists(ck_dir), "the refused checkpoint is gone")

        stop_case(8)  # call 11
        moved = os.path.join(work, "moved", "plough_quick")
        shutil.copytree(case, moved)
        moved_record = os.path.join(work, "record", "moved")
        m = tillage_cases.run_case(moved, spec, beds, record_dir=moved_record, log=quiet)
        check(calls() == 12 and m["draft_force_N_mean"] == 1200 and resumed() == "not resumed",
              "the checkpoint of the case in its old folder is not resumed in the new one")

        new_build(9)
        open(os.path.join(bin_dir, "hang"), "w").close()
        hanging = os.path.join(bin_dir, "hanging")

        def terminate_when_running():
            for _ in range(400):
                if os.path.exists(hanging):
                    os.kill(os.getpid(), signal.SIGTERM)
                    return
                time.sleep(0.025)
        threading.Thread(target=terminate_when_running, daemon=True).start()
        stopped = None
        try:
            tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        except KeyboardInterrupt as e:
            stopped = e
        os.remove(os.path.join(bin_dir, "hang"))
        check(isinstance(stopped, tillage_cases.Interrupted), f"SIGTERM stops the tool as an interrupt (got {stopped!r})")
        check(os.path.exists(os.path.join(ck_dir, tillage_cases.CHECKPOINT_FILE)),
              "tillage_run was told and wrote its checkpoint before the tool stopped")
        check(signal.getsignal(signal.SIGTERM) == signal.SIG_DFL, "the tool's SIGTERM handler is put back")
        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        check(calls() == 14 and m["draft_force_N_mean"] == 1400 and resumed() == ck_dir, "the next run resumes from it")

        shutil.rmtree(os.path.join(work, "results"))
        os.makedirs(ck_dir)
        with open(os.path.join(ck_dir, tillage_cases.CHECKPOINT_FILE), "w") as f:
            f.write("state")
        m = tillage_cases.run_case(case, spec, beds, record_dir=record, log=quiet)
        check(calls() == 14 and not os.path.exists(ck_dir), "a case restored from the record keeps no checkpoint")

        named = [tillage_cases.portable(n, case) for n in tillage_cases.named_files(case)]
        check("config/machine/tractor.yaml" in named and "urdf/in_situ_plough.urdf" in named, f"the named files: {named}")
        check(any(n.startswith("urdf/meshes/in_situ_plough/") and n.endswith(".stl") for n in named),
              f"the shared URDF's meshes are named files: {named}")
        tillage_cases.ROOT = other_root  # its config is a copy the check may change
        third = os.path.join(work, "record", "third")
        m = tillage_cases.run_case(moved_case, spec, beds, record_dir=third, log=quiet)
        check(calls() == 14 and m["draft_force_N_mean"] == 1400, "the other checkout's same tractor: restored, not run")
        with open(os.path.join(other_root, "config", "machine", "tractor.yaml"), "a") as f:
            f.write("# another tractor\n")
        m = tillage_cases.run_case(moved_case, spec, beds, record_dir=third, log=quiet)
        check(calls() == 15 and m["draft_force_N_mean"] == 1500, "a changed tractor file runs the case again")
        tillage_cases.ROOT = ROOT

        class RunArgs:
            cmd = "run"

        def interrupted_by(e):
            def cmd_run(_):
                raise e
            return tillage_cases.run_report_main("check", RunArgs(), cmd_run, None)
        check(interrupted_by(tillage_cases.Interrupted()) == 143, "SIGTERM: exit code 143")
        check(interrupted_by(KeyboardInterrupt()) == 130, "Ctrl-C: exit code 130")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
