# make validate: the papers' conditions run headless (tools/validate.py), and docs/validation.md
# generated from the runs' metrics.json and config/validation/paper_tables.yaml.
# runs: a scenario, its profile, and overrides - `set`: scenario keys; `implement`: keys of the
# implement's parameter file (config/implements), regenerated into the run's folder.
# The headline runs are at the `standard` profile, the cheapest level within 5 % of the finest
# (docs/accuracy.md); the effect pairs and the arrangements stay at `quick`, where a factor's two
# levels are compared with each other on the same bed rather than with a paper's number, unless
# their effect is not resolved there.
profile: quick
runs:
  # Seed 000 read 3 azimuths of 5 heaps: five fillings of the rig (particle seeds), 15 readings pooled.
  repose: {scenario: angle_of_repose, profile: standard, seeds: [21, 22, 23, 24, 25]}
  plough_optimum: {scenario: in_situ_plough, profile: standard}
  plough_width_low: {scenario: in_situ_plough, implement: {plough.width: 0.228}}
  plough_width_high: {scenario: in_situ_plough, implement: {plough.width: 0.312}}
  plough_share_low: {scenario: in_situ_plough, implement: {plough.share_angle_deg: 35.0}}
  plough_share_high: {scenario: in_situ_plough, implement: {plough.share_angle_deg: 45.0}}
  plough_cutting_low: {scenario: in_situ_plough, implement: {plough.cutting_angle_deg: 25.0}}
  plough_cutting_high: {scenario: in_situ_plough, implement: {plough.cutting_angle_deg: 30.0}}
  # Seed 001's own simulation: the single tooth at 1.26 m/s and 274 r/min for 1 s (~95 %), and its
  # Box-Behnken's factors one at a time about the centre point (32 deg, 25 mm, 1.6 m/s; table 5), at
  # the standard profile: at quick's 12 mm grains the 25 mm tooth is one grain wide. The passes are
  # scaled by 1.26 m/s over their speed so they end at the same place in the bin.
  tooth_optimum: {scenario: single_tooth_crushing, profile: standard}
  tooth_tilt_low: {scenario: single_tooth_crushing, profile: standard, set: {machine.speed_kmh: 5.76, run.tillage_time: 0.79},
                   implement: {single_tooth.tooth_tilt_deg: 27.0}}
  tooth_tilt_high: {scenario: single_tooth_crushing, profile: standard, set: {machine.speed_kmh: 5.76, run.tillage_time: 0.79},
                    implement: {single_tooth.tooth_tilt_deg: 37.0}}
  tooth_speed_low: {scenario: single_tooth_crushing, profile: standard, set: {machine.speed_kmh: 3.96, run.tillage_time: 1.145}}  # 1.1 m/s
  tooth_speed_high: {scenario: single_tooth_crushing, profile: standard, set: {machine.speed_kmh: 7.56, run.tillage_time: 0.6}}   # 2.1 m/s
  strip_optimum: {scenario: strip_tiller, profile: standard}
  # Seed 002's own simulation: the rotary mechanism alone (its crushing rate and the arrangements).
  rotor_optimum: {scenario: strip_rotor, profile: standard}
  strip_double_helix: {scenario: strip_rotor}
  strip_single_helix: {scenario: strip_rotor, implement: {strip_tiller.arrangement: single_helix}}
  strip_one_way_helix: {scenario: strip_rotor, implement: {strip_tiller.arrangement: one_way_helix}}
  # Five fillings of the ridged bed (particle seeds), pooled: one pass has 9 seedlings, so one
  # injured seedling there is 11.1 points of the injury rate; five passes make it 2.2.
  disc_optimum: {scenario: disc_cultivator, profile: standard, seeds: [19, 20, 21, 22, 23]}
  # The paper's coded +-1 levels (table 2: depth 0.06-0.15 m, speed 4-7 km/h, angle 20-60 deg over
  # +-1.682), one factor at a time about the optimum (0.13 m, 4.6 km/h, 52 deg).
  disc_depth_low: {scenario: disc_cultivator, set: {machine.depth_control.working_depth: 0.078},
                   implement: {disc_cultivator.working_depth: 0.078}}
  disc_depth_high: {scenario: disc_cultivator, set: {machine.depth_control.working_depth: 0.132},
                    implement: {disc_cultivator.working_depth: 0.132}}
  disc_speed_low: {scenario: disc_cultivator, set: {machine.speed_kmh: 4.608}}
  # The pass shortened by 4.6 / 6.392 so its load window opens at the same place in the bin (at 2.0 s
  # the window opened at 1.2 s, 0.07 s before the front reached the wall clearance: 9 samples).
  disc_speed_high: {scenario: disc_cultivator, set: {machine.speed_kmh: 6.392, run.tillage_time: 1.44}}
  disc_angle_low: {scenario: disc_cultivator, implement: {disc_cultivator.adjusting_angle_deg: 28.1}}
  disc_angle_high: {scenario: disc_cultivator, implement: {disc_cultivator.adjusting_angle_deg: 51.9}}

# Our value at the papers' conditions next to theirs. goal: within `tolerance` (percentage points for % metrics) of `target`
# (which paper value), or inside `band`; and each metric of `requires` at its value.
headline:
  # The angle of a heap still being fed (or still sliding) is not a repose angle: the rig's own
  # at-rest flag gates the goal.
  - {id: repose_angle, run: repose, metric: angle_of_repose_deg, unit: deg, paper: {measured: 39.0, simulated: 37.75},
     target: measured, tolerance: 2.0, requires: {heap_rested: 1}}
  - {id: plough_fall_rate, run: plough_optimum, metric: soil_fall_rate_pct, unit: "%", paper: {simulated: 81.17, measured: 78.62},
     target: simulated, tolerance: 5.0}
  - {id: tooth_crushing, run: tooth_optimum, metric: crushing_rate_pct, unit: "%", paper: {simulated: 95.0, measured: 98.45},
     target: simulated, tolerance: 5.0}
  - {id: rotor_crushing, run: rotor_optimum, metric: crushing_rate_pct, unit: "%", paper: {simulated: 93.26, measured: 92.97},
     target: simulated, tolerance: 5.0}
  - {id: strip_flatness, run: strip_optimum, metric: surface_flatness_mm, unit: mm, paper: {simulated: 17.3, measured: 18.4},
     target: simulated, tolerance: 5.0}
  - {id: strip_width, run: strip_optimum, metric: strip_width_mm, unit: mm, paper: {measured: 300.9}, target: measured,
     tolerance: 5.0}
  - {id: disc_ridge, run: disc_optimum, metric: ridge_height_mm, unit: mm, paper: {band: [50, 100]}, band: [50, 100]}
  # Seed 003's field counts at its optimum (JB/T 7864-1999 on the ridges): the reasons the machine exists.
  - {id: disc_weeding, run: disc_optimum, metric: weeding_rate_pct, unit: "%", paper: {measured: 95.2}, target: measured,
     tolerance: 5.0}
  - {id: disc_injury, run: disc_optimum, metric: seedling_injury_pct, unit: "%", paper: {measured: 3.9}, target: measured,
     tolerance: 5.0}

# Directions of effects: ours = metric(high) - metric(low); the paper's from its table.
effects:
  - {id: plough_width, factor: "plough width 228 -> 312 mm", metric: soil_fall_rate_pct, low: plough_width_low,
     high: plough_width_high, paper: {table: seed_000_pb_effects, effect: width}}
  - {id: plough_share, factor: "share angle 35 -> 45 deg", metric: soil_fall_rate_pct, low: plough_share_low,
     high: plough_share_high, paper: {table: seed_000_pb_effects, effect: share_angle}}
  - {id: plough_cutting, factor: "cutting angle 25 -> 30 deg", metric: soil_fall_rate_pct, low: plough_cutting_low,
     high: plough_cutting_high, paper: {table: seed_000_pb_effects, effect: cutting_angle}}
  - {id: tooth_tilt, factor: "tooth end tilt 27 -> 37 deg", metric: crushing_rate_pct, low: tooth_tilt_low,
     high: tooth_tilt_high, paper: {table: seed_001_table_5, factor: tilt_deg, low: 27, high: 37, response: crushing_rate_pct}}
  - {id: tooth_speed, factor: "forward speed 1.1 -> 2.1 m/s", metric: crushing_rate_pct, low: tooth_speed_low,
     high: tooth_speed_high, paper: {table: seed_001_table_5, factor: speed_m_s, low: 1.1, high: 2.1, response: crushing_rate_pct}}
  - {id: disc_depth, factor: "depth 78 -> 132 mm", metric: ridge_height_mm, low: disc_depth_low, high: disc_depth_high,
     paper: {table: seed_003_table_3, factor: X1, low: -1, high: 1, response: ridge_height_m}}
  - {id: disc_speed, factor: "speed 4.6 -> 6.4 km/h", metric: ridge_height_mm, low: disc_speed_low, high: disc_speed_high,
     paper: {table: seed_003_table_3, factor: X2, low: -1, high: 1, response: ridge_height_m}}
  - {id: disc_angle, factor: "adjusting angle 28 -> 52 deg", metric: ridge_height_mm, low: disc_angle_low, high: disc_angle_high,
     paper: {table: seed_003_table_3, factor: X3, low: -1, high: 1, response: ridge_height_m}}

# Which level is best (the paper's level by the mean of its table's runs at each level).
best_of:
  - {id: strip_arrangement_crushing, factor: blade arrangement, metric: crushing_rate_pct, best: max,
     runs: {single_helix: strip_single_helix, double_helix: strip_double_helix, one_way_helix: strip_one_way_helix},
     paper: {table: seed_002_table_4, factor: C, response: crushing_rate_pct}}
  - {id: strip_arrangement_flatness, factor: blade arrangement, metric: surface_flatness_mm, best: min,
     runs: {single_helix: strip_single_helix, double_helix: strip_double_helix, one_way_helix: strip_one_way_helix},
     paper: {table: seed_002_table_4, factor: C, response: surface_flatness_mm}}

# Why we think a goal is missed, printed only next to a miss (docs/validation.md says which).
why_missed:
  rotor_crushing: >-
    Run 2026-12-24 at standard (103 300 grains of 7 mm, 1.8 s of pass, 1450 s) with the breaking
    stretch chosen on seed 001's single tooth (break_ratio 1.19), carried unchanged, so this row
    is a prediction: every grain of the work zone lost a bond (eq 34: 100 %), 99.995 % of the
    zone's bonds and 46.2 % of the bin's ended, and no clod of 40 mm or more is left in the zone.
    Eq 34 counts a grain as crushed when any one of its about eight bonds broke, so it saturates
    before the bond count does; on the tooth, where the zone's bonds read 97-98 %, the grains read
    99.9-100 % as well. The paper's 93.26 % is for its clumps of 2 mm grains worked for 12 s; ours
    is 6.7 points above it, 1.7 beyond the goal. At quick (12.5 mm grains, 2026-12-18, ratio 1.05)
    it also read 100 %. Not the open rear face's slump, which reaches into the zone (see
    strip_width): the same record's grains of the strip to 150 mm deep read 100 % at x 0.6-0.9 m
    as at 0.2-0.5 (7.8 bonds lost a grain in both), and 81 % at 0.9-1.2, which the rotor had not
    wholly passed when the pass ended.
  strip_arrangement_crushing: >-
    All three arrangements ran to the end on 2026-12-24 (quick, 12.5 mm grains, break_ratio 1.19,
    guard 75 %; at 1.05 and a 50 % guard the single and one-way helix had stopped) and each breaks
    every bond of the work zone (100 %; 55.2-55.8 % of the bin's): the zone's rate saturates, so
    no order is read. See the rotor's headline row for why eq 34 saturates first.
  strip_flatness: >-
    Re-run 2026-12-24 with seed 001's breaking stretch (break_ratio 1.19) on the tiled bed:
    21.6 +-2.6 mm (23.8 +-2.1 mm at 1.05 the same day, 21.4 +-3.1 mm on build 0229b8b6), draft
    587 +-48 N (653 at 1.05; 327 on 0229b8b6), torque 171 +-10 N m (169; 127).
    The flatness is the standard deviation of the top of the soil resting on the bed along the
    worked strip behind the rotor; grains still in flight are left out (the rotor throws some 2 m
    high). It was 30, 34, 25 +-2.0, 21.4 +-3.1 and 21.8 +-2.3 mm at 19, 12.5, 9, 7 (the standard
    profile) and 6.3 mm grains (docs/accuracy.md, build 0229b8b6), against the paper's 17.3 mm; the
    bed with no tool in the bin reads 23 mm at 12.5 mm grains, so at the quick profile much of it
    is the roughness of a surface of 25 mm grains. The paper's grains are clumps under 40 mm in
    size, worked for 12 s; we do not tune it.
  disc_ridge: >-
    Since 2026-12-18 the bed carries the paper's ridges (900 mm rows, assumed 150 mm high with a
    200 mm crest; config/scenarios/disc_cultivator.yaml), the working depth is set from the crests'
    top, and H1 is eq 12's rise of the crest over the ridge before the pass, from the resting soil
    of the cross-section over 1.4 m. A standard run (12 mm grains, seed 19) read 4.2 +-5.2 mm against the
    50-100 mm band on 2026-12-25 (9.2 on the build after it; 12.0 +-4.6 mm before 2026-12-25, when the unit's furrow tine still stood 70 mm
    above the furrow floor; now it works 80 mm into it, docs/implements.md). Since 2026-12-25 the
    row pools five fillings of the bed (particle seeds 19-23): 9.2, 8.7, 3.2, 4.8 and 3.7 mm, mean
    5.9 +-1.3 mm (the fillings' scatter over the root of five; each filling's own scatter between
    stations is 5-7 mm); with no tool in the bin
    the crest reads -2.6 mm (quick), so the pass raises it by 6-12 mm. The discs at 52 deg and 4.6 km/h cut the flanks and push the soil across
    towards the crest, but little of it climbs onto the crest (eq 13's throw height (vm cos
    alpha)^2 / 2g is only 32 mm at this deflection, under three grain diameters). The
    unit's S-shaped tines and small mouldboards, which the paper uses to lift the loosened soil
    onto the ridge, are in the model, but at 12 mm grains a 20 mm gap between disc and mouldboard
    is less than two grains. The three effects below were run at quick (15 mm grains) and are
    within their noise or of the sign the soil volume gives.
  disc_weeding: >-
    Weeds are grains in the top 25 mm of the flanks and furrow (100 per m2 assumed), removed when
    uprooted (moved more than 30 mm) or buried (20 mm more soil over them). The standard run's five
    fillings remove 376 of 490 (76.7 %: 320 uprooted, 56 buried; 72.4-81.6 % a filling) against the
    field's 95.2 %; with no tool 0 of 98.
    Before 2026-12-25 the furrow tine stood above the furrow floor and the run removed 52 (53.1 %:
    48 uprooted, 4 buried): the tine working the floor takes the furrow's weeds (the quick runs now
    read 60-88 %, 54 % without it). The discs reach the lower flanks, and the weeds on the upper
    flanks and beside the crest are neither cut nor covered, because, as the ridge height shows,
    little soil is thrown onto the ridge: the rest of the weeding rate follows the hilling.
  disc_injury: >-
    A seedling is injured when a tool strikes its stem, when it is uprooted (its anchor moved more
    than 20 mm) or buried over half its height. With 9 seedlings a pass, one is 11 points, so the
    row pools five fillings of the bed (particle seeds 19-23; 2026-12-25): 13 of 45 injured (28.9
    +-4.4 %; 1, 3, 3, 3 and 3 a filling): 11 uprooted, 2 struck, none buried, against the field's
    3.9 %; with no tool 0 of 9. The first filling alone had read 1 of 9 (11.1 %) and, on the build
    before, 0 of 9, which met the goal by a count of zero. The quick runs (15 mm grains, where the
    20 mm rule is 1.3 grain radii) read 22-78 %, all of it uprooted stems. Most injuries are the
    20 mm uprooting rule: at 12 mm grains a stem's anchor moves a grain's diameter when the soil
    beside it is loosened, and JB/T 7864's injury (a plant damaged or pulled) is not a 20 mm move of
    the root; the rule's threshold against the grain size is the open question (issue 31).
  strip_width: >-
    Re-run 2026-12-24 with seed 001's breaking stretch (break_ratio 1.19, docs/calibration.md) on
    the tiled bed: one station of five read walls, at -290 and +279 mm (569 mm; the bin's side
    walls stand at +-300 mm), the other four none. The reading is the crossing from worked to
    unworked soil at half the rotor's depth (moved more than two radii, or lost a bond), and on
    this bed the gaps are worked as well. Of the grains that started 75 mm deep and 75-135 mm
    beyond the strip's edge (particles.csv, bonds_lost), those behind the rotor (x 0.2-1.0 m) moved
    7-20 mm (median; two radii are 14 mm) and 81-95 % of them lost a bond (2.3-4.6 of about 8);
    ahead of it (x 1.2-1.8 m), where only the subsoilers had passed, they moved under 1 mm and none
    lost one. So the rotor's strip ends in no wall: the soil beside it fails as the rotor passes,
    and a bond that ends at 19 % stretch leaves it without cohesion to stand, where the field's
    untilled gap stands. This is the soil, not the reading (issue 30's soil at the scene's
    grains). With break_ratio 1.05 no station read a wall (70 % of the bin's bonds ended, 56 %
    now). The half-maximum span of the surface soil's motion, the reading until 2026-12-18, gave
    324 mm at this profile (build 0229b8b6) and narrows with the grain size (434, 374, 350, 324,
    320 mm at 19, 12.5, 9, 7, 6.3 mm, docs/accuracy.md). Two findings of 2026-12-25 (the same
    record's particles.csv, grains that started 40-110 mm deep in the gaps, y 0.2-0.3 m either side):
    the metric zone (x 0.2-0.5 m) lies within the slump of the rear face the rotor enters through
    and the pass opens: those grains moved 15-25 mm backwards (median), against 7-10 mm at x 0.5-0.8
    and about 1 mm at 0.8-1.2, so the zone's gaps are worked by the face's slump as well as by the
    rotor. Away from the face (x 0.8-1.1 m, 75 mm deep) the gaps are still worked well beyond the
    strip: the share of grains moved more than two radii falls through one half at about -260 and
    +190 mm (a strip about 450 mm wide by movement alone), and the share that lost a bond stays
    above one half to within 10-30 mm of the side walls. The bond is not what lets the gap go: on
    the rotor-only scene at quick (12.5 mm grains) a breaking stretch of 50 % instead of 19 % left
    every station unread as well, the bin's bonds ended 49.8 % against 55.8 %, and at x 0.8-1.1 m
    the gap grains 25-50 mm from the side walls still moved 20-36 mm (median; 20-42 mm at 19 %).
    The standard pass with the surface and crushing zones moved out of the slump to x 0.6-0.9 m
    (2026-12-25, not a record, 1827 s): three stations of five read walls, 547-569 mm apart (mean
    561 +-7), the flatness 46.4 +-5.4 mm (21.6 at 0.2-0.5, where the thrown soil has settled
    longer), the crushing 99.99 %: the zone's place is not what keeps the width from 300 mm.
  disc_speed: >-
    On the ridged bed (quick, 15 mm grains, 2026-12-25, the furrow tine in the floor) the faster
    pass reads -1.3 mm of ridge (4.5 to 3.2 mm) with a noise of +-19.1 mm between the two runs,
    against the paper's +13.7 mm over its coded range (seed 003, table 3): within noise, sign not
    resolved (2026-12-18, tine above the floor: -0.6 +-25.8 mm). At 2 sigma the paper's effect needs
    about (19.1 / 13.7)^2 = 1.9 times the stations of these runs: a longer pass or more beds, and a
    ridge that rises by more than a grain (see the headline row).
  disc_angle: >-
    Seed 003 does not say how its adjusting angle gamma sets the discs' deflection alpha (the disc
    plane's angle to the travel in top view) and tilt beta; in our reading of its angle-adjusting
    part (src/implements/disc_cultivator.cpp) the deflection is gamma. On the ridged bed (quick,
    2026-12-25) the ridge rises 1.7 mm at 28.1 deg and 5.3 mm at 51.9 deg, +3.5 +-21.1 mm: within
    noise (2026-12-18, furrow tine above the floor: +8.9 +-23.3 mm). The paper's field effect is -13.7 mm (table 3), and its eq 13 lowers the throw height
    (vm cos alpha)^2 / 2g with the deflection (64.8 mm at 28.1 deg, 31.7 mm at 51.9 deg at 4.6
    km/h); with rises of a grain or less the runs cannot yet tell either reading apart.
  strip_arrangement_flatness: >-
    Quick, 2026-12-24: single helix 31.9 +-1.9 mm, double 32.5 +-1.8, one-way 35.0 +-1.3, against
    the paper's 26.0 / 18.5 / 22.3 (table 4 means). The one-way helix is the roughest here; the
    single and the double differ by 0.6 +-5.3 mm (two sigma), within noise, where the paper puts
    7.5 mm between them. At quick a surface of 25 mm grains is itself about 23 mm rough (the
    flatness row), so the order needs the standard profile (about 25 min a run here).
  tooth_tilt: >-
    On seed 001's own scene at the standard profile (8 mm grains, 2026-12-24), with the bond's
    breaking stretch chosen on table 5's centre point (break_ratio 1.19, docs/calibration.md), the
    work zone's bonds broken read 97.5 +-1.8 % at 27 deg and 98.0 +-1.5 % at 37 deg (edge 25 mm,
    1.6 m/s): +0.6 +-4.7, the paper's sign but within noise; re-run on 2026-12-25 (build 010546af,
    the bond loop's other roundings at two threads) 98.2 +-1.2 and 97.9 +-1.6 %: -0.2 +-3.9, the sign
    turned by the noise it sits in. With 2026-12-18's bond (break_ratio
    1.05) both ended all but a few of the zone's bonds (99.96 and 99.88 %). The paper's +6.6 is the
    mean of its four runs at each tilt, all away from the centre in edge or speed (77.7-91.2 %),
    while its centre reads 96.7-98.0 %: its surface falls steeply in every direction from the
    centre, ours hardly moves with the tilt. The share of all the bin's bonds that broke, the
    other reading, moves the same way (22.8 to 23.1 %; 23.1 to 23.3 % on 2026-12-25).
  tooth_speed: >-
    At the standard profile (2026-12-24, break_ratio 1.19) the zone's bonds broken read 99.5 +-0.4 %
    at 1.1 m/s and 83.1 +-7.5 % at 2.1 m/s (99.4 +-0.4 and 84.0 +-7.3 on 2026-12-25): -16.4 +-15.1
    (-15.4 +-14.6), resolved and of the paper's sign, 14 times
    its -1.16. One tooth at 274 r/min advances 0.24 m a turn at 1.1 m/s and 0.46 m at 2.1 m/s, so
    at the higher speed soil between its bites is left whole (the zone's five slabs scatter from
    one to the next, hence the error); the paper's roller teeth (seed 001's field machine) follow
    each other, its single-tooth simulation does not say how it counted.

# Notes on goals met, where the reading needs a caveat (printed under the misses).
notes:
  repose_angle: >-
    Met since 2026-12-25 on the five fillings of the goal (seeds 21-25, the rig's standard profile:
    12 000 grains of 1.2 mm, soil 0.15 J/m2 with the printed rolling friction 0.051, every heap at
    rest, all of the soil out): 36.87, 40.15, 41.85, 40.79 and 38.36 deg, the 15 azimuth readings
    pooled 39.60 deg against the measured 39 (the paper's EDEM 37.75). The goal is met by 0.6 deg,
    less than the fillings' own standard error (their standard deviation 1.99 deg over the root of
    5: 0.89; the readings' pooled error 0.64 counts a heap's three azimuths as independent, which
    they are not): one filling, as the record held before, cannot tell 37 from 41 deg. Each filling
    took 1016-1725 s on 2 cores (1278 s with the machine otherwise idle). How the soil was chosen
    (the surface energy swept on this rig, on the contact laws of 2026-12-18; 0.2 J/m2 arches the
    outlet, 0.1 reads 34.1 deg) is in docs/scenarios.md, "What runs found". Two limits stay: the
    angle was not converged in grain size on the old laws (docs/accuracy.md: the rig's ladder of
    2026-12-17 climbs 2.5 deg a step below 1.2 mm; not re-run on these), so the calibration is of
    the soil at this grain size and the default step together; and only the surface energy was calibrated, where the paper fitted four parameters
    together (Box-Behnken over 29 runs; `tillage_doe calibrate-repose` builds that design).
  plough_fall_rate: >-
    Met since 2026-12-24, by the box's reading, not by a steady pass. Since 2026-12-25 the scene
    carries the loam calibrated at its own 8 mm grains (docs/calibration.md, loam_8mm: 6.67 J/m2
    with the printed rolling friction 0.051, the scaled rig's nearest heap at rest, 33.7 deg against
    the measured 39) instead of the 1.2 mm rig's soil of the old rolling law (1.67 J/m2 at 8 mm,
    rolling friction 0.1). Old soil (the record of 2026-12-24) against new, standard (214 000 spheres
    in a 1.2 m wide bin, the bed poured as four tiles in 91 s, the pass 731 s): fall rate 84.29 ->
    83.07 % (400 mm box 82.86 -> 82.42 %), draft 1344 +-8 -> 1292 +-11 N, inversion 0.07 -> 0.26 %,
    deepest overlap 54.4 -> 60.1 %. What follows was measured on the old soil. The standard
    run read 84.3 % (the 400 mm deep box: 82.9 %), draft 1344 +-8 N, inversion 0.07 %. In the
    0.7 m bin it read 91.1 % (draft 1509 N): the side walls, 0.11 m from the body's chest cutting
    plate, held the soil the body pushes aside (quick, one bed each: 89.7 / 81.2 / 76.7 / 80.5 %
    and 1706 / 1488 / 1497 / 1497 N in bins 0.7 / 1.2 / 1.6 / 2.2 m wide; the bin is the narrowest
    whose draft holds within 1 %, docs/scenarios.md). The slice is not turned:
    ParaView frames every 0.1 s of a quick pass show the share lifting it and the chest carrying it
    up and over the board's lower edge, not round with the board, into a heap that rides over the
    body up to 150 mm above the surface; under the wing the furrow is open, and behind the body the
    heap slumps back in its original order. The heap grows along the whole pass: the draft climbs
    while the body is fully in the soil (quick: 1166 N at 0.8-1.0 s to 1790 N at 1.6-1.8 s;
    standard: a rise of 451 N over the load window), and the share of the furrow bed's volume left
    in place, in 0.2 m windows behind the body, climbs from 0.56 at x 0.3-0.5 m to 0.67, 0.70, 0.73
    and 0.79 at 1.1-1.3 m (standard). So the box's 84 % depends on where the box lies on that climb;
    a steady fall rate needs a body that releases what it gathers. Why it gathers is not found.
    Two suspects were ruled out at quick on the same bed (2026-12-24): four times the surface
    energy (a grain's pull-off 3.3 times its weight instead of 0.8) and the lowest lift angle of
    table 4 (19.52 deg: the chest's landside edge 105 mm above the surface instead of 145) leave
    the climb as it was (window shares 0.51-0.78 and 0.54-0.81 against 0.50-0.77; draft 1211 ->
    1868 and 1136 -> 1827 N from 0.8 to 1.6 s against 1166 -> 1790 N; fall rate 83.2 and 85.1 %
    against 81.7 %). The soil-steel friction takes part: at 0.2 instead of the printed 0.5 (a bed
    of its own, the walls being steel) the shares start higher and still climb (0.65-0.83), the
    draft climbs from 930 to 1464 N, the fall rate reads 86.8 % and the inversion 2.8 %.
  plough_effects: >-
    The three effects of seed 000's table 6 in the 1.2 m bin (quick, one run per level), on the soil
    calibrated at 8 mm (2026-12-25; the old soil's in brackets, 2026-12-24): width 228 -> 312 mm
    83.3 -> 79.7 %, -3.7 (85.0 -> 81.2, -3.8; paper -2.4); share angle 35 -> 45 deg 84.3 -> 81.4 %,
    -2.9 (86.7 -> 81.2, -5.4; paper -2.75); cutting angle 25 -> 30 deg 79.4 -> 72.7 %, -6.7 (80.1 ->
    75.3, -4.8; paper -2.2): the paper's signs with either soil; the new soil brings the share
    angle's to the paper's size and widens the cutting angle's excess over the paper's from 2.6 to
    4.5 points. The quick drafts fell by 4-10 %
    (1246-1563 N against 1359-1655). The difference of two runs scatters by about 1.8 points (two
    beds at quick, 2026-12-17), so the width's and the share angle's effects are signs at about two
    sigma. In the 0.7 m bin the width's effect had the opposite sign (+2.3): the walls' hold on the
    pushed soil changes with the body's width.
