#!/usr/bin/python3
"""make validate: run the papers' conditions and write docs/validation.md from the results.

  validate.py run    [--config C] [--runs DIR] [--record DIR] [--bed-cache DIR] [--only ID ...]
  validate.py report [--config C] [--runs DIR] [--tables T] [--doc FILE] [--figures DIR]

`run` runs every run of the config (tools/tillage_cases.py; finished runs are kept) into
DIR/<run id>/ (default results/validation) and copies each into the record, docs/runs/validation.
`report` reads only the stored metrics.json files (default: the record) and the papers' tables, so the
page can be regenerated (and tested) without simulating anything. A run that is missing or
failed shows as "not run" and counts as a miss.
"""
import math
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tillage_cases  # noqa: E402

ROOT = tillage_cases.ROOT
load_yaml = tillage_cases.load_yaml
write_atomically = tillage_cases.write_atomically


def cmd_run(args):
    cfg = check_config(load_yaml(args.config), args.config)
    profile = cfg.get("profile", "quick")
    runs = tillage_cases.select_only(list(cfg["runs"].items()), args.only, lambda r: {r[0]}, f"a run of {args.config}")
    cases = [((case_id,), case_spec) for run_id, spec in runs
             for case_id, case_spec in cases_of(run_id, dict(spec, profile=spec.get("profile", profile)))]
    return tillage_cases.run_cases("validate", cases, args.runs, args.bed_cache, args.record, "run(s)")


def cases_of(run_id, spec):
    """The cases a run is made of: itself, or with `seeds` one filling per particle seed
    (<run>/seed_<n>), which the report pools (load_run)."""
    seeds = spec.get("seeds")
    if not seeds:
        return [(run_id, spec)]
    base = {k: v for k, v in spec.items() if k != "seeds"}
    out = []
    for seed in seeds:
        sets = dict(base.get("set") or {})
        sets["particles.seed"] = seed
        out.append((f"{run_id}/seed_{seed}", dict(base, set=sets)))
    return out


# Every key a validation config may hold, so that a misspelt one (`require:` for `requires:`) is an
# error naming it rather than a goal silently checked without it.
CONFIG_KEYS = {"profile", "runs", "headline", "effects", "best_of", "why_missed", "notes"}
ENTRY_KEYS = {
    "headline": {"id", "run", "metric", "unit", "paper", "target", "tolerance", "band", "requires"},
    "effects": {"id", "factor", "metric", "low", "high", "paper"},
    "best_of": {"id", "factor", "metric", "best", "runs", "paper"},
}


def check_config(cfg, path):
    if not isinstance(cfg, dict):
        raise ValueError(f"{path}: not a mapping of {', '.join(sorted(CONFIG_KEYS))}")
    tillage_cases.refuse_unknown_keys(cfg, CONFIG_KEYS, path)
    for run_id, spec in (cfg.get("runs") or {}).items():
        tillage_cases.refuse_unknown_keys(spec, tillage_cases.SPEC_KEYS | {"seeds"}, f"{path}: runs.{run_id}")
    for section, allowed in ENTRY_KEYS.items():
        for i, entry in enumerate(cfg.get(section) or []):
            tillage_cases.refuse_unknown_keys(entry, allowed, f"{path}: {section}[{i}] ({entry.get('id', 'no id')})")
    return cfg


# ---- the papers' side -------------------------------------------------------------------------

def table_rows(table):
    cols = table["columns"]
    return [dict(zip(cols, r)) for r in table["rows"]]


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def paper_effect(ref, tables):
    """The paper's effect of a factor (high minus low) from its table."""
    t = tables[ref["table"]]
    if "effects" in t:
        return t["effects"][ref["effect"]], t["source"]
    rows = table_rows(t)
    f, y = ref["factor"], ref["response"]
    hi = [r[y] for r in rows if math.isclose(r[f], ref["high"])]
    lo = [r[y] for r in rows if math.isclose(r[f], ref["low"])]
    if not hi or not lo:
        raise ValueError(f"{t['source']}: no runs at {f} = {ref['low']} / {ref['high']}")
    return mean(hi) - mean(lo), f"{t['source']}, mean of {len(hi)} vs {len(lo)} runs"


def paper_best(ref, best, tables):
    t = tables[ref["table"]]
    rows = table_rows(t)
    f, y = ref["factor"], ref["response"]
    levels = {}
    for r in rows:
        levels.setdefault(r[f], []).append(r[y])
    means = {t[f"levels_{f}"][lv]: mean(v) for lv, v in levels.items()}
    pick = max if best == "max" else min
    return pick(means, key=means.get), means, t["source"]


# ---- our side ---------------------------------------------------------------------------------

def runs_used(cfg):
    """Every run the page reads, once each, in the order the page first reads it."""
    ids = [h["run"] for h in cfg.get("headline", [])]
    for e in cfg.get("effects", []):
        ids += [e["low"], e["high"]]
    for b in cfg.get("best_of", []):
        ids += list(b["runs"].values())
    return list(dict.fromkeys(ids))


def filling_dirs(runs_dir, run_id):
    """A run's fillings (cases_of) that have finished, in seed order."""
    path = os.path.join(runs_dir, run_id)
    if not os.path.isdir(path):
        return []
    return [os.path.join(path, d) for d in sorted(os.listdir(path))
            if d.startswith("seed_") and os.path.exists(os.path.join(path, d, "metrics.json"))]


def load_run(runs_dir, run_id):
    """A run's metrics, its fillings pooled; None if it has not run."""
    path = os.path.join(runs_dir, run_id)
    if os.path.exists(os.path.join(path, "metrics.json")):
        return tillage_cases.load_metrics(path)
    fillings = filling_dirs(runs_dir, run_id)
    return tillage_cases.pooled_metrics([tillage_cases.load_metrics(f) for f in fillings]) if fillings else None


def our_value(runs_dir, run_id, metric):
    m = load_run(runs_dir, run_id)
    return None if m is None else m.get(metric, float("nan"))


def noise_of_difference(runs_dir, a, b, metric):
    """Twice the combined standard error of metric(b) - metric(a), or None where a run has none."""
    sems = [our_value(runs_dir, r, tillage_cases.sem_key(metric)) for r in (a, b)]
    if any(e is None or math.isnan(e) for e in sems):
        return None
    return 2.0 * math.hypot(*sems)


def noise_note(diff, band):
    return "" if band is None or diff is None or math.isnan(diff) or abs(diff) > band else " (within noise)"


def failed_conditions(runs_dir, h):
    """A headline's `requires` (metric: value) that its run does not satisfy, as page text; '' if none.

    A number can be in range and still not be the quantity the paper measured: a repose angle read from
    a heap that is still being fed is one such case, so the heap's own at-rest flag gates it."""
    failed = []
    for metric, want in (h.get("requires") or {}).items():
        got = our_value(runs_dir, h["run"], metric)
        if got is None:
            continue  # a run that never ran is already a miss, shown as "not run"
        if math.isnan(got) or not math.isclose(got, want):
            failed.append(f"{metric} {fmt(got, 0)}, needs {fmt(float(want), 0)}")
    return "; ".join(failed)


def fmt(v, digits=2):
    if v is None:
        return "not run"
    if isinstance(v, float) and math.isnan(v):
        return "none"
    return f"{v:.{digits}f}"


def sign_word(v):
    if v is None or math.isnan(v):
        return "none"
    return "+" if v > 0 else "-" if v < 0 else "0"


def report(cfg, tables, runs_dir, figures_dir=None, tables_path="config/validation/paper_tables.yaml"):
    """The page as a string, and the list of (id, met) verdicts."""
    why = cfg.get("why_missed", {}) or {}
    verdicts, misses = [], []
    out = ["# Validation against the papers", "",
           f"Generated by `make validate` (tools/validate.py) from the runs in `{os.path.relpath(runs_dir, ROOT)}` "
           f"(profile `{cfg.get('profile', 'quick')}`) and `{tables_path}`; do not edit by hand.", ""]
    builds = tillage_cases.builds_line(
        (os.path.relpath(d, runs_dir), d) for r in runs_used(cfg) for d in (filling_dirs(runs_dir, r) or [os.path.join(runs_dir, r)]))
    if builds:
        out += [builds, ""]
    other = [f"{r} (`{spec['profile']}`)" for r, spec in (cfg.get("runs") or {}).items() if "profile" in spec]
    if other:
        out += ["Runs at another profile: " + ", ".join(other) + ".", ""]
    out += ["## Headline metrics at the papers' optimum conditions", "",
           "| metric | run | ours | paper (simulated) | paper (measured) | difference | goal | met |",
           "|---|---|---|---|---|---|---|---|"]
    for h in cfg.get("headline", []):
        ours = our_value(runs_dir, h["run"], h["metric"])
        p = h["paper"]
        unit = h.get("unit", "")
        if unit == "%":
            unit = "pp"  # differences of percentages are percentage points
        if "band" in h:
            lo, hi = h["band"]
            met = ours is not None and not math.isnan(ours) and lo <= ours <= hi
            diff = "" if ours is None or math.isnan(ours) else (f"{ours - hi:+.2f} {unit} above" if ours > hi else
                                                               f"{ours - lo:+.2f} {unit} below" if ours < lo else "inside")
            goal = f"inside {lo}-{hi} {unit}"
            sim, meas = "-", f"band {lo}-{hi}"
        else:
            target = p[h["target"]]
            met = ours is not None and not math.isnan(ours) and abs(ours - target) <= h["tolerance"]
            diff = "" if ours is None or math.isnan(ours) else f"{ours - target:+.2f} {unit}"
            goal = f"within {h['tolerance']} {unit} of the {h['target']}"
            sim, meas = fmt(p.get("simulated")) if "simulated" in p else "-", fmt(p.get("measured")) if "measured" in p else "-"
        failed = failed_conditions(runs_dir, h)
        met = met and not failed
        verdicts.append((h["id"], met))
        if not met:
            misses.append(h["id"])
        verdict = "yes" if met else "**no**" + (f" ({failed})" if failed else "")
        out.append(f"| `{h['metric']}` | {h['run']} | {fmt(ours)} | {sim} | {meas} | {diff} | {goal} | {verdict} |")
    out += ["", "## Directions of effects", "",
            "Ours: the metric at the high level minus at the low level, the other factors at the optimum; `±` is "
            "twice the combined standard error of the two runs where they report one, and `within noise` marks an "
            "effect smaller than that. The paper's: from its table (source column).", "",
            "| factor | metric | ours low | ours high | our effect | paper effect | source | same sign |",
            "|---|---|---|---|---|---|---|---|"]
    for e in cfg.get("effects", []):
        lo, hi = our_value(runs_dir, e["low"], e["metric"]), our_value(runs_dir, e["high"], e["metric"])
        ours = None if lo is None or hi is None else hi - lo
        pe, src = paper_effect(e["paper"], tables)
        met = ours is not None and not math.isnan(ours) and ours != 0 and (ours > 0) == (pe > 0)
        verdicts.append((e["id"], met))
        if not met:
            misses.append(e["id"])
        band = noise_of_difference(runs_dir, e["low"], e["high"], e["metric"])
        ours_s = f"{fmt(ours)} ({sign_word(ours)})" + ("" if band is None else f" ±{fmt(band)}")
        out.append(f"| {e['factor']} | `{e['metric']}` | {fmt(lo)} | {fmt(hi)} | {ours_s} | "
                   f"{pe:+.3g} ({sign_word(pe)}) | {src} | {'yes' if met else '**no**'}{noise_note(ours, band)} |")
    out += ["", "## Best level", "",
            "| factor | metric | ours per level | our best | paper means per level | paper best | same |", "|---|---|---|---|---|---|---|"]
    for b in cfg.get("best_of", []):
        ours = {lv: our_value(runs_dir, rid, b["metric"]) for lv, rid in b["runs"].items()}
        valid = {k: v for k, v in ours.items() if v is not None and not math.isnan(v)}
        pick = max if b["best"] == "max" else min
        our_best = None
        if len(valid) == len(ours) and len(set(valid.values())) == len(valid):
            our_best = pick(valid, key=valid.get)
        pb, pmeans, src = paper_best(b["paper"], b["best"], tables)
        met = our_best == pb
        # Within noise when the best is closer to the runner-up than twice their combined error.
        note = ""
        if our_best and len(valid) > 1:
            runner_up = pick((k for k in valid if k != our_best), key=valid.get)
            note = noise_note(valid[our_best] - valid[runner_up],
                              noise_of_difference(runs_dir, b["runs"][runner_up], b["runs"][our_best], b["metric"]))
        verdicts.append((b["id"], met))
        if not met:
            misses.append(b["id"])
        ours_s = ", ".join(f"{k} {fmt(v)}" for k, v in ours.items())
        pm_s = ", ".join(f"{k} {v:.2f}" for k, v in pmeans.items())
        out.append(f"| {b['factor']} | `{b['metric']}` | {ours_s} | {our_best or 'tie or none'}{note} | {pm_s} ({src}) | {pb} | "
                   f"{'yes' if met else '**no**'} |")
    met_n = sum(1 for _, m in verdicts if m)
    out += ["", "## Summary", "", f"{met_n} of {len(verdicts)} goals met."]
    if misses:
        out += ["", "## Misses, and why we think so", ""]
        for m in misses:
            out.append(f"- **{m}**: {why.get(m, 'not explained yet.')}")
    notes = cfg.get("notes", {}) or {}
    if notes:
        out += ["", "## Notes", ""]
        for k, text in notes.items():
            out.append(f"- **{k}**: {text}")
    if figures_dir:
        fig = headline_figure(cfg, runs_dir, figures_dir)
        if fig:
            out += ["", f"![ours against the papers]({os.path.relpath(fig, os.path.dirname(figures_dir.rstrip('/')) or '.')})"]
    return "\n".join(out) + "\n", verdicts


def headline_figure(cfg, runs_dir, figures_dir):
    """Every headline row on one scale, the paper's reference value (or band's middle) = 1: the goal's
    range as a grey bar (the paper's band, or its value +- the tolerance), the paper's value as a tick,
    and ours as a point with twice its standard error where the run reports one."""
    plt = tillage_cases.pyplot()
    rows = []
    for h in cfg.get("headline", []):
        v = our_value(runs_dir, h["run"], h["metric"])
        e = our_value(runs_dir, h["run"], tillage_cases.sem_key(h["metric"]))
        if "band" in h:
            lo, hi = h["band"]
            ref = 0.5 * (lo + hi)
        else:
            ref = h["paper"][h["target"]]
            lo, hi = ref - h["tolerance"], ref + h["tolerance"]
        rows.append((h["id"], ref, lo / ref, hi / ref, None if v is None else v / ref,
                     None if e is None or math.isnan(e) else 2.0 * e / ref))
    if not rows:
        return None
    os.makedirs(figures_dir, exist_ok=True)
    fig, ax = plt.subplots(figsize=(9.5, 3.6))
    for x, (label, ref, lo, hi, v, e) in enumerate(rows):
        ax.bar(x, hi - lo, 0.5, bottom=lo, color="0.85", label="goal (paper's band or value +- tolerance)" if x == 0 else None)
        ax.plot([x - 0.25, x + 0.25], [1.0, 1.0], color="0.4", lw=1, label="paper" if x == 0 else None)
        if v is not None and not math.isnan(v):
            ax.errorbar(x, v, yerr=e, fmt="o", color="tab:red", capsize=3, label="tillage_sim (+-2 sem)" if x == 0 else None)
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels([r[0] for r in rows], rotation=20, ha="right", fontsize=8)
    ax.set_ylabel("value / paper's value")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    path = os.path.join(figures_dir, "validation_headline.png")
    tillage_cases.save_figure_atomically(fig, path, dpi=120)
    plt.close(fig)
    return path


def cmd_report(args):
    cfg = check_config(load_yaml(args.config), args.config)
    tables = load_yaml(args.tables)
    text, verdicts = report(cfg, tables, os.path.abspath(args.runs), args.figures or None,
                            os.path.relpath(os.path.abspath(args.tables), ROOT))
    write_atomically(args.doc, text)
    print(f"validate: {sum(1 for _, m in verdicts if m)} of {len(verdicts)} goals met; wrote {args.doc}")
    return 0


def main(argv):
    ap, report_args = tillage_cases.run_report_cli(__doc__, os.path.join(ROOT, "config", "validation", "validation.yaml"),
                                                   os.path.join(ROOT, "results", "validation"),
                                                   os.path.join(tillage_cases.RECORD, "validation"))
    report_args.add_argument("--tables", default=os.path.join(ROOT, "config", "validation", "paper_tables.yaml"))
    report_args.add_argument("--doc", default=os.path.join(ROOT, "docs", "validation.md"))
    report_args.add_argument("--figures", default=os.path.join(ROOT, "docs", "figures"))
    args = ap.parse_args(argv)
    return tillage_cases.run_report_main("validate", args, cmd_run, cmd_report)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
