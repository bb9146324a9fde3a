#!/usr/bin/env python3
"""Writes the small car-following step logs the `satsim render` CLI test reads.

step_log_small.csv: 12 s at 10 Hz in the format of sim/car/step_log.h ("%.9g" doubles):
the gap closes, headway falls below 0.7 s at 5.6 s, the haptic action switches on at
3.0 s and off at 9.0 s, the driver looks away from 4.0 to 5.0 s, contact at 10.0-10.4 s.
step_log_bad.csv: the same header and first rows, with a gap_m that is not a number on line 5.
Run from this folder: python3 make_step_logs.py
"""

import math

COLUMNS = ["time_s", "lead_position_m", "ego_position_m", "lead_speed_mps", "ego_speed_mps",
           "lead_accel_mps2", "ego_accel_mps2", "gap_m", "headway_s", "inverse_ttc_per_s",
           "headway_bin", "inverse_ttc_bin", "state_bin", "pedal_position", "brake_pedal",
           "foot_force_N", "haptic_force_N", "action", "reward", "eyes_on_road", "collision"]
INTS = {"headway_bin", "inverse_ttc_bin", "state_bin", "action", "eyes_on_road", "collision"}


def rows():
    for step in range(121):
        t = step * 0.1
        ego_v = 20.0
        lead_v = 18.0 if t > 2.0 else 20.0
        headway = 2.0 - 1.4 * t / 6.0 if step < 60 else 0.55
        gap = headway * ego_v
        ego_x = ego_v * t
        action = 1 if 30 <= step < 90 else 0
        yield {
            "time_s": t, "lead_position_m": ego_x + gap + 4.5, "ego_position_m": ego_x,
            "lead_speed_mps": lead_v, "ego_speed_mps": ego_v, "lead_accel_mps2": 0.0,
            "ego_accel_mps2": 0.0, "gap_m": gap, "headway_s": headway,
            "inverse_ttc_per_s": (ego_v - lead_v) / gap, "headway_bin": min(8, int(headway / 0.5)),
            "inverse_ttc_bin": 4, "state_bin": min(8, int(headway / 0.5)) * 9 + 4,
            "pedal_position": 0.3 + 0.2 * math.sin(t), "brake_pedal": 0.0, "foot_force_N": 5.0,
            "haptic_force_N": 10.0 * action, "action": action, "reward": 0.0,
            "eyes_on_road": 0 if 40 <= step < 50 else 1, "collision": 1 if 100 <= step < 105 else 0,
        }


def line(r):
    return ",".join(("%d" % r[c]) if c in INTS else ("%.9g" % r[c]) for c in COLUMNS) + "\n"


header = ",".join(COLUMNS) + "\n"
lines = [line(r) for r in rows()]
with open("step_log_small.csv", "w") as f:
    f.write(header + "".join(lines))
bad = lines[:6]
fields = bad[3].split(",")
fields[COLUMNS.index("gap_m")] = "4O.0"  # letter O for a zero: line 5 of the file
bad[3] = ",".join(fields)
with open("step_log_bad.csv", "w") as f:
    f.write(header + "".join(bad))
