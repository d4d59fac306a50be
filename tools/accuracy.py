#!/usr/bin/python3
"""make accuracy: error against run time for every scenario (config/accuracy/accuracy.yaml).

  accuracy.py run    [--config C] [--runs DIR] [--record DIR] [--bed-cache DIR] [--only SCENARIO[/LEVEL] ...]
  accuracy.py report [--config C] [--runs DIR] [--doc FILE] [--csv FILE] [--figures DIR]

`run` runs each level of each scenario headless into DIR/<scenario>/<level>/ (default
results/accuracy; finished levels are kept, and copied into the record, docs/runs/accuracy).
`report` reads the stored metrics.json files only (default: the record): for each headline metric, the
relative error |m - m_ref| / |m_ref| against the finest level, the wall time (bed preparation
excluded: beds are cached), the observed convergence order in particle size (least-squares slope
of log error over log radius, the levels at the default time step), the cheapest level whose
headline metrics are all within the tolerance - what `standard` should be - and the cheapest level
for each metric alone. An entry runs the scenario it is named after, or the one its `scenario:`
names (a second ladder of one scenario: a variant of its physics, in folders of its own). A
scenario's `profile_by` (a subset of its metrics) names the metrics that choose `standard` when the
others are reported but too costly to converge (the page says which).

A run's metric carries its own statistical error where the run reports one (`<metric>_sem`, with
a trailing `_mean` dropped: the batch-means error of a time-averaged load about its trend, the
scatter between stations of a surface metric; the standard error of a repose heap's azimuths,
which tillage_cases.load_metrics derives). A scenario's `replicas: {level, seeds}` runs that
level again on other beds (the seed check); a metric with no error of its own takes the scatter
between those beds (three or more) at every level. A difference from the reference smaller than twice the combined
error sqrt(sem^2 + sem_ref^2) is marked as within noise, and where the reference's own 2-sigma
band is wider than the tolerance the choice of `standard` cannot be decided from the runs.
"""
import math
import os
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tillage_cases  # noqa: E402

ROOT = tillage_cases.ROOT
load_yaml = tillage_cases.load_yaml
write_atomically = tillage_cases.write_atomically
sem_key = tillage_cases.sem_key


def cmd_run(args):
    cfg = check_config(load_yaml(args.config), args.config)
    cases = ordered_cases(cfg)
    cases = tillage_cases.select_only(cases, args.only, lambda c: {c[0], f"{c[0]}/{c[1]}"},
                                      f"a scenario or scenario/level of {args.config}")
    return tillage_cases.run_cases("accuracy", [((scenario, name), spec) for scenario, name, spec in cases], args.runs,
                                   args.bed_cache, args.record, "level(s)")


# Every key an accuracy config may hold, so that a misspelt one (`radious:`, `profile-by:`) is an
# error naming it rather than a level run, or a profile chosen, without it.
CONFIG_KEYS = {"scenarios", "within"}
SCENARIO_KEYS = {"scenario", "metrics", "profile_by", "note", "levels", "replicas"}
LEVEL_KEYS = {"name", "profile", "radius", "set"}
REPLICA_KEYS = {"level", "seeds"}


def positive_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0


def check_config(cfg, path):
    if not isinstance(cfg, dict) or not isinstance(cfg.get("scenarios"), dict):
        raise ValueError(f"{path}: needs `scenarios:`, a mapping of scenario name to its metrics and levels")
    tillage_cases.refuse_unknown_keys(cfg, CONFIG_KEYS, path)
    within = cfg.get("within", 0.05)
    if not (positive_number(within) and within < 1):
        raise ValueError(f"{path}: within must be a relative tolerance in (0, 1), got {within!r}")
    for scenario, sc in cfg["scenarios"].items():
        where = f"{path}: scenarios.{scenario}"
        if not isinstance(sc, dict):
            raise ValueError(f"{where}: not a mapping of {', '.join(sorted(SCENARIO_KEYS))}")
        tillage_cases.refuse_unknown_keys(sc, SCENARIO_KEYS, where)
        if "scenario" in sc:
            known = sorted(os.path.splitext(f)[0] for f in os.listdir(os.path.join(ROOT, "config", "scenarios"))
                           if f.endswith(".yaml"))
            if sc["scenario"] not in known:
                raise ValueError(f"{where}.scenario: {sc['scenario']!r} is not a scenario (allowed: {', '.join(known)})")
        if not sc.get("metrics") or not sc.get("levels"):
            raise ValueError(f"{where}: needs metrics (a list of metric names) and levels (coarse to fine)")
        names = set()
        for i, lv in enumerate(sc["levels"]):
            if not isinstance(lv, dict):
                raise ValueError(f"{where}.levels[{i}]: not a mapping of {', '.join(sorted(LEVEL_KEYS))}, got {lv!r}")
            at = f"{where}.levels[{i}] ({lv.get('name', 'no name')})"
            tillage_cases.refuse_unknown_keys(lv, LEVEL_KEYS, at)
            missing = [k for k in ("name", "profile", "radius") if k not in lv]
            if missing:
                raise ValueError(f"{at}: needs {', '.join(missing)}")
            if not positive_number(lv["radius"]):
                raise ValueError(f"{at}: radius must be the mean particle radius in m, > 0, got {lv['radius']!r}")
            if lv["name"] in names:
                raise ValueError(f"{at}: a second level named {lv['name']!r} (each level has its own folder)")
            names.add(lv["name"])
        tillage_cases.refuse_unknown_keys(sc.get("replicas"), REPLICA_KEYS, f"{where}.replicas")
    return cfg


def scenario_of(ladder, sc):
    """The scenario a ladder runs: its `scenario:`, so that one scenario can have a second ladder (a
    variant of its physics, in a folder of its own), or else the scenario it is named after."""
    return sc.get("scenario", ladder)


def ordered_cases(cfg):
    """(scenario, folder name, case spec) in run order: level by level across the scenarios, so the
    cheap levels of every scenario are done before the expensive finest ones (an interrupted run
    still reports every scenario), then each seed check (the level again on other beds)."""
    scenarios = list(cfg["scenarios"].items())
    out = []
    for k in range(max((len(sc["levels"]) for _, sc in scenarios), default=0)):
        for scenario, sc in scenarios:
            if k < len(sc["levels"]):
                lv = sc["levels"][k]
                out.append((scenario, lv["name"], {"scenario": scenario_of(scenario, sc), "profile": lv["profile"],
                                                   "set": lv.get("set") or {}}))
    for scenario, sc in scenarios:
        out += [(scenario, name, spec) for name, spec in replica_specs(scenario, sc)]
    return out


def replica_specs(scenario, sc):
    """(folder name, case spec) of each seed of the scenario's `replicas: {level, seeds}`."""
    rep = sc.get("replicas")
    if not rep:
        return []
    levels = {lv["name"]: lv for lv in sc["levels"]}
    if rep.get("level") not in levels:
        raise tillage_cases.CaseError(f"{scenario}: replicas.level '{rep.get('level')}' is not one of its levels "
                                      f"({', '.join(levels)})")
    lv = levels[rep["level"]]
    out = []
    for seed in rep.get("seeds") or []:
        if not isinstance(seed, int) or seed < 0:
            raise tillage_cases.CaseError(f"{scenario}: replicas.seeds must be non-negative integers, got {seed!r}")
        over = dict(lv.get("set") or {}, **{"particles.seed": seed})  # set after the level's own keys
        out.append((f"{lv['name']}_seed{seed}", {"scenario": scenario_of(scenario, sc), "profile": lv["profile"],
                                                  "set": over}))
    return out


def seed_runs(scenario, sc, scenario_dir):
    """The seed check's runs that have finished, base level first: (name, seed, metrics)."""
    rep = sc.get("replicas")
    if not rep:
        return []
    base = rep["level"]
    runs = [(base, None)] + [(n, spec["set"]["particles.seed"]) for n, spec in replica_specs(scenario, sc)]
    out = []
    for n, seed in runs:
        d = os.path.join(scenario_dir, n)
        if not os.path.exists(os.path.join(d, "metrics.json")):
            continue
        if seed is None:  # the base level runs on the scene's own seed
            scenario_yaml = os.path.join(d, "scenario.yaml")
            seed = load_yaml(scenario_yaml)["particles"].get("seed", 1) if os.path.exists(scenario_yaml) else f"as {base}"
        out.append((n, seed, tillage_cases.load_metrics(d)))
    return out


def scatter_between(runs, metric):
    """Sample standard deviation of the metric between the runs (its finite values) and how many."""
    vals = [m.get(metric, float("nan")) for _, _, m in runs]
    vals = [v for v in vals if math.isfinite(v)]
    return tillage_cases.sample_std(vals), vals


def seed_check(scenario, sc, scenario_dir, ref):
    """Lines of the page comparing the replicas' scatter with the runs' own errors, and CSV rows of
    the replicas (errors against the reference row `ref`)."""
    rep = sc.get("replicas")
    if not rep:
        return [], []
    base = rep["level"]
    runs = seed_runs(scenario, sc, scenario_dir)
    if len(runs) < 2:
        return [f"Seed check: {len(runs)} of the {1 + len(rep.get('seeds') or [])} beds of `{base}` have run; "
                "nothing to compare.", ""], []
    radius = next(lv["radius"] for lv in sc["levels"] if lv["name"] == base)
    csv = []
    for n, _, m in runs:
        if n == base:  # already in the ladder's rows
            continue
        for k in sc["metrics"]:
            e = m.get(sem_key(k))
            noise = noise_2sigma(e, ref["sems"][k], ref["values"][k])
            csv.append(f"{scenario},{n},{radius},{m.get('particles')},{m.get('time_step_s')},{m.get('wall_time_s')},{k},"
                       f"{m.get(k, float('nan'))},{relative_error(m.get(k, float('nan')), ref['values'][k])},"
                       f"{'' if e is None else e},{'' if not math.isfinite(noise) else noise}")
    out = [f"Seed check: `{base}` on {len(runs)} beds (particle seeds {', '.join(str(r[1]) for r in runs)}), "
           "the run-to-run scatter that `±` estimates from one run:", "",
           "| seed | " + " | ".join(sc["metrics"]) + " |", "|" + "---|" * (1 + len(sc["metrics"]))]
    for _, seed, m in runs:
        out.append(f"| {seed} | " + " | ".join(fmt(m.get(k, float("nan")), 4) +
                                             (f" ±{fmt(m[sem_key(k)], 2)}" if m.get(sem_key(k)) is not None else "")
                                             for k in sc["metrics"]) + " |")
    parts = []
    for k in sc["metrics"]:
        sd, vals = scatter_between(runs, k)
        sems = [m[sem_key(k)] for _, _, m in runs if m.get(sem_key(k)) is not None and math.isfinite(m[sem_key(k)])]
        mean = sum(vals) / len(vals) if vals else float("nan")
        text = f"`{k}` {fmt(sd, 2)} ({fmt(100 * sd / abs(mean), 2) if mean else 'inf'} % of the mean)"
        if sems:
            text += f" against ±{fmt(math.sqrt(sum(x * x for x in sems) / len(sems)), 2)} from each run"
        parts.append(text)
    out += ["", "Sample standard deviation between the beds: " + "; ".join(parts) + ".", ""]
    return out, csv


def relative_error(v, ref):
    if v is None or ref is None or math.isnan(v) or math.isnan(ref):
        return float("nan")
    if ref == 0.0:
        return 0.0 if v == 0.0 else float("inf")
    return abs(v - ref) / abs(ref)


def noise_2sigma(sem, sem_ref, ref):
    """Twice the combined standard error of a difference from the reference, relative to it."""
    if sem is None or sem_ref is None or ref is None or not ref or math.isnan(sem) or math.isnan(sem_ref):
        return float("nan")
    return 2.0 * math.hypot(sem, sem_ref) / abs(ref)


def line_fit(xs, ys, weights=None):
    """Weighted least-squares line y = a + b x through the finite points, as (a, b); None with fewer
    than two points or with every x the same."""
    ws = weights if weights is not None else [1.0] * len(xs)
    pts = [(x, y, w) for x, y, w in zip(xs, ys, ws) if math.isfinite(x) and math.isfinite(y)]
    if len(pts) < 2:
        return None
    s0 = sum(w for _, _, w in pts)
    mx = sum(w * x for x, _, w in pts) / s0
    my = sum(w * y for _, y, w in pts) / s0
    sxx = sum(w * (x - mx) ** 2 for x, _, w in pts)
    if sxx == 0:
        return None
    b = sum(w * (x - mx) * (y - my) for x, y, w in pts) / sxx
    return my - b * mx, b


def bed_scatter(scenario, sc, scenario_dir):
    """{metric: sample standard deviation between the seed check's beds}, with at least three beds
    that all have the metric."""
    runs = seed_runs(scenario, sc, scenario_dir)
    if len(runs) < 3:
        return {}
    out = {}
    for k in sc["metrics"]:
        sd, vals = scatter_between(runs, k)
        if len(vals) == len(runs):
            out[k] = sd
    return out


def analyse(sc, scenario_dir, scenario=""):
    """Rows (one per level that ran) with errors; the reference level's name; orders; choice.
    A metric a run gives no error for takes the seed check's scatter between beds (flagged)."""
    scatter = bed_scatter(scenario, sc, scenario_dir)
    rows = []
    for lv in sc["levels"]:
        d = os.path.join(scenario_dir, lv["name"])
        if not os.path.exists(os.path.join(d, "metrics.json")):
            continue
        m = tillage_cases.load_metrics(d)
        rows.append({"level": lv["name"], "radius": lv["radius"], "half_dt": "time_step" in (lv.get("set") or {}),
                     "particles": m.get("particles"), "dt": m.get("time_step_s"), "wall": m.get("wall_time_s"),
                     "values": {k: m.get(k, float("nan")) for k in sc["metrics"]},
                     "sems": {k: m.get(sem_key(k), scatter.get(k)) for k in sc["metrics"]},
                     "from_beds": {k: m.get(sem_key(k)) is None and k in scatter for k in sc["metrics"]}})
    if not rows:
        return rows, None, {}, None
    ref = rows[-1]
    for r in rows:
        r["errors"] = {k: relative_error(r["values"][k], ref["values"][k]) for k in sc["metrics"]}
        r["noise"] = {k: noise_2sigma(r["sems"][k], ref["sems"][k], ref["values"][k]) for k in sc["metrics"]}
    ref["own_noise"] = {k: noise_2sigma(ref["sems"][k], 0.0, ref["values"][k]) for k in sc["metrics"]}
    orders = {}
    size_levels = [r for r in rows[:-1] if not r["half_dt"]]
    for k in sc["metrics"]:
        xs = [math.log(r["radius"]) for r in size_levels]
        ys = [math.log(r["errors"][k]) if r["errors"][k] > 0 else float("nan") for r in size_levels]
        fit = line_fit(xs, ys)
        orders[k] = fit[1] if fit else None
    return rows, ref["level"], orders, None


def has_errors(rows, k):
    """Every row gives metric k an error of its own (or its beds' scatter)."""
    return all(e is not None and math.isfinite(e) and e > 0 for e in (r["sems"][k] for r in rows))


def trend_errors(rows, k, order):
    """{level: relative error from the reference by the fitted trend v = v_inf + c r^order} over the
    levels at the default time step, the reference included, weighted by 1/sem^2. None without a
    positive order, with fewer than three such levels, or where a level has no error of its own.
    Where each run's noise is wider than the tolerance the points cannot say which level is within
    it; the trend through all of them can. Without errors a point's distance from the trend cannot
    be told from noise, so the points decide."""
    pts = [r for r in rows[:-1] if not r["half_dt"]] + [rows[-1]]
    pts = [r for r in pts if math.isfinite(r["values"][k])]
    if order is None or not math.isfinite(order) or order <= 0 or len(pts) < 3 or pts[-1] is not rows[-1]:
        return None
    if not has_errors(pts, k):
        return None
    w = [1.0 / r["sems"][k] ** 2 for r in pts]
    x = [r["radius"] ** order for r in pts]
    y = [r["values"][k] for r in pts]
    fit = line_fit(x, y, w)
    if fit is None:
        return None
    c = fit[1]
    at_ref = fit[0] + c * x[-1]
    if at_ref == 0:
        return None
    return {r["level"]: abs(c * (xi - x[-1]) / at_ref) for r, xi in zip(pts[:-1], x)}


def profile_metrics(scenario, sc):
    """The metrics that choose the `standard` profile (`profile_by`, default every headline metric)."""
    chosen = sc.get("profile_by") or sc["metrics"]
    unknown = [k for k in chosen if k not in sc["metrics"]]
    if unknown:
        raise tillage_cases.CaseError(f"{scenario}: profile_by {', '.join(unknown)} not among its metrics "
                                      f"({', '.join(sc['metrics'])})")
    return chosen


def cheapest_within(rows, metrics, tol, or_noise=False, errors=None):
    """The cheapest level whose every metric is within the tolerance (or_noise: or within its noise);
    errors: {metric: {level: error}} to judge by instead of each run's own (the trend's)."""
    def close(r, k):
        e = errors[k].get(r["level"], math.inf) if errors else r["errors"][k]
        n = r["noise"][k]
        return math.isfinite(e) and (e <= tol or (or_noise and math.isfinite(n) and e <= n))
    ok = [r for r in rows[:-1] if all(close(r, k) for k in metrics)]
    return min(ok, key=lambda r: r["wall"]) if ok else None


def cell(r, k, ref):
    if not math.isfinite(r["values"][k]):
        return "none (the run gives no value)"
    v = fmt(r["values"][k], 4)
    if r["sems"][k] is not None:
        v += f" ±{fmt(r['sems'][k], 2)}" + (" (beds)" if r["from_beds"][k] else "")
    if r["level"] == ref:
        return f"{v} (ref)"
    e, n = r["errors"][k], r["noise"][k]
    err = fmt(100 * e, 2) + " %"
    if math.isfinite(n):
        err += f", 2σ {fmt(100 * n, 2)} %" + (" : noise" if e <= n else "")
    return f"{v} ({err})"


def fmt(v, d=3):
    if v is None:
        return "-"
    if isinstance(v, float) and not math.isfinite(v):
        return "none" if math.isnan(v) else "inf"
    return f"{v:.{d}g}"


def plot(scenario, sc, rows, figures_dir):
    plt = tillage_cases.pyplot()
    os.makedirs(figures_dir, exist_ok=True)
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for k in sc["metrics"]:
        pts = [(r["wall"], r["errors"][k], r["level"]) for r in rows[:-1] if math.isfinite(r["errors"][k]) and r["errors"][k] > 0]
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=k)
        for p in pts:
            ax.annotate(p[2], (p[0], p[1]), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.axhline(0.05, color="grey", lw=0.8, ls="--")
    ax.set_xlabel("wall time of the run part (s, 2 cores)")
    ax.set_ylabel(f"relative error vs {rows[-1]['level']}")
    ax.set_title(scenario, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(figures_dir, f"accuracy_{scenario}.png")
    tillage_cases.save_figure_atomically(fig, path, dpi=120)
    plt.close(fig)
    return path


def report(cfg, runs_dir, figures_dir=None, doc_dir=None):
    tol = cfg.get("within", 0.05)
    out = ["# Error against run time", "",
           "Generated by `make accuracy` (tools/accuracy.py, config/accuracy/accuracy.yaml) from the runs in "
           f"`{os.path.relpath(runs_dir, ROOT)}`; do not edit by hand. Errors are relative to the last (finest) level "
           "that ran; wall time is the run part on this 2-core machine (prepared beds are cached). The order is the "
           "least-squares slope of log(error) over log(mean particle radius) across the levels at the default time "
           "step (the reference excluded); a run-to-run scatter of the metric shows up as a small or negative order. "
           "`±` is the run's own standard error of the metric (batch means of a time-averaged load over five spans of "
           "its window, about their trend; the scatter between stations of a surface metric, or between a heap's azimuths; `(beds)`: the metric has no error of "
           "its own and takes the scatter between the beds of the seed check); `2σ` is twice the combined error of the "
           "difference from the reference, relative to it, and `: noise` marks an error smaller than that.", ""]
    csv = ["scenario,level,radius_m,particles,time_step_s,wall_time_s,metric,value,relative_error,sem,noise_2sigma"]
    for scenario, sc in cfg["scenarios"].items():
        scenario_dir = os.path.join(runs_dir, scenario)
        rows, ref, orders, _ = analyse(sc, scenario_dir, scenario)
        out += [f"## {scenario}", ""]
        if scenario_of(scenario, sc) != scenario:
            out += [f"Runs scenario `{scenario_of(scenario, sc)}` (config/scenarios/{scenario_of(scenario, sc)}.yaml).", ""]
        if len(rows) < 2:
            out += [f"Fewer than two levels have run ({len(rows)} of {len(sc['levels'])}); nothing to compare.", ""]
            continue
        missing = [lv["name"] for lv in sc["levels"] if lv["name"] not in {r["level"] for r in rows}]
        if missing:
            out += [f"Not run: {', '.join(missing)}; the reference is `{ref}`.", ""]
        names = [lv["name"] for lv in sc["levels"]] + [n for n, _ in replica_specs(scenario, sc)]
        builds = tillage_cases.builds_line((n, os.path.join(scenario_dir, n)) for n in names)
        if builds:
            out += [builds, ""]
        head = "| level | radius (mm) | particles | dt (s) | wall (s) | " + " | ".join(f"{k} (error)" for k in sc["metrics"]) + " |"
        out += [head, "|" + "---|" * (5 + len(sc["metrics"]))]
        for r in rows:
            cells = [cell(r, k, ref) for k in sc["metrics"]]
            out.append(f"| {r['level']} | {1000 * r['radius']:.2f} | {fmt(r['particles'], 6)} | {fmt(r['dt'], 3)} | "
                       f"{fmt(r['wall'], 3)} | " + " | ".join(cells) + " |")
            for k in sc["metrics"]:
                sem = "" if r["sems"][k] is None else r["sems"][k]
                noise = "" if r["level"] == ref or not math.isfinite(r["noise"][k]) else r["noise"][k]
                csv.append(f"{scenario},{r['level']},{r['radius']},{r['particles']},{r['dt']},{r['wall']},{k},"
                           f"{r['values'][k]},{r['errors'][k]},{sem},{noise}")
        out += ["", "Observed order in particle size: " +
                ", ".join(f"`{k}` {fmt(o, 2) if o is not None else 'n/a (fewer than two levels with an error)'}"
                          for k, o in orders.items()) + "."]
        deciding = profile_metrics(scenario, sc)
        which = "headline metric" if deciding == sc["metrics"] else "metric that chooses the profile (" + \
            ", ".join(f"`{k}`" for k in deciding) + ")"
        best = cheapest_within(rows, deciding, tol)
        if best:
            out.append(f"Cheapest level with every {which} within {100 * tol:g} % of `{ref}`: `{best['level']}` "
                       f"({fmt(best['wall'], 3)} s of wall time).")
        else:
            out.append(f"No level below `{ref}` has every {which} within {100 * tol:g} % of it.")
            trends = {k: trend_errors(rows, k, orders[k]) for k in deciding}
            if all(trends.values()):
                by_trend = cheapest_within(rows, deciding, tol, errors=trends)
                out.append("By the trend fitted through the levels at the default time step and the reference (value = "
                           "v∞ + c radius^order, weighted by 1/±²) the errors "
                           "from its value at `" + ref + "` are " +
                           "; ".join(f"`{k}` " + ", ".join(f"{n} {fmt(100 * e, 2)} %" for n, e in trends[k].items())
                                     for k in deciding) +
                           f": the cheapest level within {100 * tol:g} % by the trend is " +
                           (f"`{by_trend['level']}` ({fmt(by_trend['wall'], 3)} s)." if by_trend else "none."))
            elif bare := [k for k in deciding if not has_errors(rows, k)]:
                out.append("No trend decides: " + ", ".join(f"`{k}`" for k in bare) + " has no error of its own at "
                           "every level, so a point's distance from a trend cannot be told from noise.")
            elif within_noise := cheapest_within(rows, deciding, tol, or_noise=True):
                out.append(f"The cheapest level whose every miss is within the noise is `{within_noise['level']}` "
                           f"({fmt(within_noise['wall'], 3)} s).")
        if len(sc["metrics"]) > 1:
            per = []
            for k in sc["metrics"]:
                b = cheapest_within(rows, [k], tol)
                per.append(f"`{k}` " + (f"`{b['level']}` ({fmt(b['wall'], 3)} s)" if b else f"none below `{ref}`"))
            out.append(f"Cheapest level within {100 * tol:g} % metric by metric: " + ", ".join(per) + ".")
        wide = [k for k in sc["metrics"] if math.isfinite(rows[-1]["own_noise"][k]) and rows[-1]["own_noise"][k] > tol]
        if wide:
            out.append("The reference's own 2σ band is wider than the tolerance for " +
                       ", ".join(f"`{k}` (±{fmt(100 * rows[-1]['own_noise'][k], 2)} %)" for k in wide) +
                       f": these runs cannot decide which level is within {100 * tol:g} % of the converged value.")
        check, check_csv = seed_check(scenario, sc, scenario_dir, rows[-1])
        if check:
            out += [""] + check[:-1]
            csv += check_csv
        if sc.get("note"):
            out += ["", " ".join(str(sc["note"]).split())]
        if figures_dir:
            fig = plot(scenario, sc, rows, figures_dir)
            out += ["", f"![{scenario}]({os.path.relpath(fig, doc_dir or os.path.dirname(figures_dir))})"]
        out.append("")
    return "\n".join(out) + "\n", "\n".join(csv) + "\n"


def cmd_report(args):
    cfg = check_config(load_yaml(args.config), args.config)
    doc, csv = report(cfg, os.path.abspath(args.runs), args.figures or None, os.path.dirname(os.path.abspath(args.doc)))
    write_atomically(args.doc, doc)
    write_atomically(args.csv, csv)
    print(f"accuracy: wrote {args.doc} and {args.csv}")
    return 0


def main(argv):
    ap, report_args = tillage_cases.run_report_cli(__doc__, os.path.join(ROOT, "config", "accuracy", "accuracy.yaml"),
                                                   os.path.join(ROOT, "results", "accuracy"),
                                                   os.path.join(tillage_cases.RECORD, "accuracy"))
    report_args.add_argument("--doc", default=os.path.join(ROOT, "docs", "accuracy.md"))
    report_args.add_argument("--csv", default=os.path.join(ROOT, "docs", "accuracy.csv"))
    report_args.add_argument("--figures", default=os.path.join(ROOT, "docs", "figures"))
    args = ap.parse_args(argv)
    return tillage_cases.run_report_main("accuracy", args, cmd_run, cmd_report)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
