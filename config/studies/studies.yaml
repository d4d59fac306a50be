# make studies (tools/studies.py): each paper's designed experiment, point by point on its scene,
# fitted with the paper's model beside the paper's own table (config/validation/paper_tables.yaml).
# A study names the table (its rows are the points, in the paper's order), the factors (the table's
# column, the natural levels coded -1 and +1 - `low`, `high` - or a categorical factor's `levels`;
# `coded: true` when the table prints coded levels; the scenario keys (`set`) and implement keys
# (`implement`) each level goes on, with `as`, an expression in the natural level x, where the key
# takes another unit), and the responses (our metric, the table's column, `scale` from the table's
# unit to ours, and the paper's goal). `pass_distance` (m) sets run.tillage_time so that every speed
# covers the same ground. A repeated point (the design's centre) runs on another particle seed.
profile: quick
studies:
  seed000_fall_rate:
    title: "Seed 000: plough width, share angle and cutting angle on the soil fall rate (Box-Behnken, 17 runs)"
    scenario: in_situ_plough
    table: seed_000_table_8
    factors:
      - {column: width_mm, name: width, low: 240, high: 280, implement: [plough.width], as: "x / 1000"}
      - {column: share_angle_deg, name: share_angle, low: 38, high: 42, implement: [plough.share_angle_deg]}
      - {column: cutting_angle_deg, name: cutting_angle, low: 23, high: 27, implement: [plough.cutting_angle_deg]}
    responses:
      - {metric: soil_fall_rate_pct, column: fall_rate_pct, goal: max}
    model: quadratic
    note: >
      The other factors at the paper's fixed values (depth 200 mm, lift angle 26 deg, opening 180 mm,
      body length 584 mm, 5.75 km/h), as the scene has them. The paper's table 8 fitted by the
      paper's model gives every coefficient of its eq 5 but the width's sign: +0.38 from the table,
      -0.38 printed (the table's four width pairs all rise with the width); the table is what both
      fits here use.
      What the study found (2026-12-25, build f301bab7be0a95e0, quick, 17 points in 0.68 h): the
      centre reads 80.13 % against 81.19 (five beds, 78.6-81.5); all three main effects are negative
      and resolved beside a coefficient's standard error of 0.36 (the repeats' 1.03 over the root of
      8): width -1.68 (p 0.010), share angle -1.12 (p 0.050), cutting angle -2.11 (p 0.003). The
      paper's table gives width +0.38 and share angle +0.48 with a maximum inside the design (width^2
      -0.72, share^2 -0.53), ours no curvature (p 0.19-0.74). Ours agree in sign with the paper's own
      screening over the wider ranges (table 6: -2.40, -2.75, -2.20; its text calls all three
      negatively correlated) and with our one-factor runs over those ranges (docs/validation.md:
      -3.7, -2.9, -6.7); the paper's table 8 model is at odds with its table 6 for the share angle
      (carried to 35 and 45 deg it gives +2.38, table 6 -2.75), while for the width (228 -> 312 mm:
      -1.43) and the cutting angle (25 -> 30 deg: -3.29) it gives table 6's sign.
  seed001_crushing:
    title: "Seed 001: tooth tilt, edge length and speed on the crushing rate (Box-Behnken, 17 runs)"
    scenario: single_tooth_crushing
    profile: standard          # at quick's 12 mm grains the 25 mm tooth is one grain wide
    table: seed_001_table_5
    pass_distance: 1.264       # the scene's 1 s at 1.26 m/s, as the validation's speed runs
    set: {guard.max_overlap_fraction: 0.7}   # why: the note
    factors:
      - {column: tilt_deg, name: tilt, low: 27, high: 37, implement: [single_tooth.tooth_tilt_deg]}
      - {column: edge_mm, name: edge, low: 20, high: 30, implement: [single_tooth.tooth_edge], as: "x / 1000"}
      - {column: speed_m_s, name: speed, low: 1.1, high: 2.1, set: [machine.speed_kmh], as: "x * 3.6"}
    responses:
      - {metric: crushing_rate_pct, column: crushing_rate_pct, goal: max}
      # Ours only: the zone along the tooth's path loses nearly all its bonds at every point, so the
      # bin's share of bonds broken and seed 001's field metric (clods under 5 cm) go beside it.
      - {metric: bonds_broken_in_bin_pct, goal: max}
      - {metric: clod_mass_under_50mm_pct, goal: max}
    model: quadratic
    note: >
      The guard is raised from the scene's 60 % of a radius to 70 %: at tilt 27 deg the tooth
      squeezes a grain under its tip past 60 % (run_01 63.2 % at t = 0.50 s, run_05 61.1 % at 0.93 s,
      2026-12-25); it is the guard that is raised, not the soil changed, and each point's deepest
      overlap (max_overlap_pct) is in its record.
      What the study found (2026-12-25, build f301bab7be0a95e0, 17 points in 0.78 h): the centre
      reads as the paper's (fitted intercept 97.36 against 97.39, the five repeats' scatter 0.78
      against 0.55) and so does the speed's curvature (speed^2 -6.17 against -6.16); edge and speed
      have the paper's signs. The speed's linear effect is 14 times the paper's (-7.98 against
      -0.58): the rotor turns at 274 r/min whatever the speed, so the tooth advances 0.24 / 0.35 /
      0.46 m a revolution at 1.1 / 1.6 / 2.1 m/s, while its path in the soil is a 0.449 m chord (0.5 m
      circle, 0.14 m deep): at 2.1 m/s successive cuts no longer meet at the working depth and leave
      bonded soil between them (the zone reads 80-85 % there, 99 % at 1.1 m/s). The tilt has no
      effect in ours (-0.18, p 0.59; the paper +3.31 and tilt^2 -7.77): in the generator the tilt
      bevels the tooth's end face, its trailing side edge x tan(tilt) shorter, and from 27 to 37 deg
      that changes by 6.1 mm at the 25 mm edge (4.9-7.3 mm over 20-30 mm), under half the 16 mm
      diameter of the standard grains: the scene cannot resolve the tilt's geometry. Not yet
      measured: the tilt at finer grains.
  seed002_rotor:
    title: "Seed 002: forward speed, rotor speed and blade arrangement on crushing and flatness (orthogonal design, 17 runs)"
    scenario: strip_rotor      # the paper's own simulation: the rotary mechanism alone
    table: seed_002_table_4
    pass_distance: 1.8         # the scene's 1.8 s at 3.6 km/h: at 1.8 km/h the fixed time left the zone half passed
    factors:
      - {column: A, name: speed, coded: true, low: 1.8, high: 5.4, set: [machine.speed_kmh]}
      - {column: B, name: rotor_speed, coded: true, low: 220, high: 260, set: [machine.drives.0.gear_ratio], as: "540 / x"}
      - {column: C, name: arrangement, levels: {-1: single_helix, 0: double_helix, 1: one_way_helix},
         implement: [strip_tiller.arrangement]}
    responses:
      - {metric: crushing_rate_pct, column: crushing_rate_pct, goal: max}
      - {metric: surface_flatness_mm, column: surface_flatness_mm, goal: min}
    model: quadratic
    note: >
      What the study found (2026-12-25, build f301bab7be0a95e0, quick, 17 points in 0.52 h): every
      point reads eq 34's crushing rate 100 %, so ours has no effect to compare (the paper's
      88.6-95.9 % and its double helix best); the zone's grains all lose a bond at every speed, rotor
      speed and arrangement, as the validation's rotor at standard does (docs/validation.md). Before
      pass_distance, the fixed 1.8 s left the zone half passed at 1.8 km/h, which read 45-53 %. The
      flatness reads 29-39 mm against 17-27 mm; it rises with the speed (+3.26 mm, p 0.004; the
      paper +1.49) and shows neither the arrangement's effect nor the curvature the paper finds
      (arrangement -1.86 and arrangement^2 +5.45 in the paper; ours +0.54 and +0.93, p 0.41-0.51,
      beside the repeats' scatter of 1.38 mm).
  seed003_ridging:
    title: "Seed 003: working depth, speed and adjusting angle on ridging, weeding and injury (rotatable central composite, 23 runs)"
    scenario: disc_cultivator
    table: seed_003_table_3
    factors:
      - {column: X1, name: depth, coded: true, low: 0.07825, high: 0.13175,
         set: [machine.depth_control.working_depth], implement: [disc_cultivator.working_depth]}
      - {column: X2, name: speed, coded: true, low: 4.608, high: 6.392, set: [machine.speed_kmh]}
      - {column: X3, name: angle, coded: true, low: 28.11, high: 51.89, implement: [disc_cultivator.adjusting_angle_deg]}
    responses:
      - {metric: ridge_height_mm, column: ridge_height_m, scale: 1000, goal: "target=75"}
      - {metric: weeding_rate_pct, column: weeding_pct, goal: max}
      - {metric: seedling_injury_pct, column: injury_pct, goal: min}
    model: quadratic
    note: >
      The field's experiment (no DEM in the paper): the table's responses were measured in the field,
      ours are the simulated pass's. The coded levels +-1.682 are the table's depth 0.06-0.15 m, speed
      4-7 km/h and angle 20-60 deg. The depth's +-1 are 78.25 and 131.75 mm, so that +-1.682 lands at
      60.0 and 150.0 mm inside the generator's 60-150 mm (78.2 and 131.8 put them at 59.92 and 150.08). What the
      study found (2026-12-25, build f301bab7be0a95e0, quick, 23 points in 0.64 h): the pass lowers the
      crest at most points (H1 -19.8 to +9.7 mm against the field's 50-100: the ridge is not hilled,
      issue 31). The working depth is the one factor ours resolves, on all three responses and with the
      paper's sign: H1 +7.7 mm a coded unit (p 1.5e-4; paper +10.3), weeding +7.3 points (p 5e-6; paper
      +0.66), injury +18.8 (p 6e-4; paper +0.19), 9 of 9 seedlings injured at the two deepest points.
      For H1 the paper's speed and angle effects (+5.9 and -6.5 mm) lie 4.6 and 5.2 of our coefficient's
      standard errors (1.46 mm) from ours (-0.9, +1.0): in the simulated pass they are not there, as the
      hilling they would act on is not. For weeding and injury the paper's speed and angle effects (0.5-0.7
      and 0.2-0.3 points) are below our standard errors (0.93 and 4.1 points: 98 weeds and 9 seedlings a
      pass, one seedling 11.1 points), so the sign counts below compare our noise with them; resolving
      them at two standard errors needs some 10 and 1000 times the markers (the error falls as one over
      the root of their count).
