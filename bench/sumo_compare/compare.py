#!/usr/bin/env python3
"""Compare the synthetic driver (delay and noise off) with SUMO's IDM on one lead profile.

SUMO runs a leader whose speed follows a time schedule of lane speed limits (a variable
speed sign; the leader is a Krauss car with sigma 0) and an IDM follower with our IDM
parameters. The follower's speedFactor is large so its desired speed is its own maxSpeed
(= v0), not the sign's limit. The leader's recorded speed then drives the lead of
satsim's Bullet world (bench target sumo_trace), whose ego is the synthetic driver with
pedal, powertrain and foot transfer. Both traces are compared every 0.1 s.

usage: compare.py [--sumo-trace PATH] [--duration-s 120] [--keep DIR]
Needs Debian's sumo (SUMO_HOME=/usr/share/sumo); standard library only.
"""

import argparse
import csv
import glob
import io
import math
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

IDM = {"a": 1.0, "b": 1.5, "s0": 2.0, "T": 1.5, "delta": 4.0, "v0": 33.3}
LENGTH_M = 4.7
SPEED0_MPS = 25.0
# Lane speed limit schedule (time_s, limit_mps) for the leader: slow-downs, a deep brake
# to 8 m/s and a recovery, all within a 120 s run.
LIMITS = [(0, 25.0), (20, 15.0), (45, 25.0), (70, 8.0), (95, 20.0)]


def equilibrium_gap_m(v):
    return (IDM["s0"] + v * IDM["T"]) / math.sqrt(1.0 - (v / IDM["v0"]) ** IDM["delta"])


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def sumo_env():
    return dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))


def run_sumo(work, duration_s, gap_m):
    write(os.path.join(work, "road.nod.xml"),
          '<nodes><node id="a" x="0" y="0"/><node id="b" x="10000" y="0"/></nodes>\n')
    write(os.path.join(work, "road.edg.xml"),
          '<edges><edge id="e" from="a" to="b" numLanes="1" speed="40"/></edges>\n')
    subprocess.run(["netconvert", "--node-files", "road.nod.xml", "--edge-files", "road.edg.xml",
                    "-o", "road.net.xml", "--no-turnarounds", "true"], cwd=work, check=True, env=sumo_env(),
                   stdout=subprocess.DEVNULL)
    steps = "".join(f'<step time="{t}" speed="{v}"/>' for t, v in LIMITS)
    write(os.path.join(work, "vss.add.xml"),
          f'<additional><variableSpeedSign id="vss" lanes="e_0">{steps}</variableSpeedSign></additional>\n')
    ego_pos = 100.0
    lead_pos = ego_pos + gap_m + LENGTH_M
    write(os.path.join(work, "cars.rou.xml"), f"""<routes>
  <vType id="lead" length="{LENGTH_M}" minGap="2.5" accel="1.5" decel="2.0" sigma="0"
         speedFactor="1" speedDev="0" maxSpeed="50" carFollowModel="Krauss"/>
  <vType id="ego" length="{LENGTH_M}" minGap="{IDM['s0']}" accel="{IDM['a']}" decel="{IDM['b']}"
         tau="{IDM['T']}" delta="{IDM['delta']}" maxSpeed="{IDM['v0']}" speedFactor="10" speedDev="0"
         emergencyDecel="9" carFollowModel="IDM"/>
  <route id="r" edges="e"/>
  <vehicle id="lead" type="lead" route="r" depart="0" departPos="{lead_pos}" departSpeed="{SPEED0_MPS}"/>
  <vehicle id="ego" type="ego" route="r" depart="0" departPos="{ego_pos}" departSpeed="{SPEED0_MPS}"/>
</routes>
""")
    subprocess.run(["sumo", "-n", "road.net.xml", "-r", "cars.rou.xml", "-a", "vss.add.xml",
                    "--step-length", "0.1", "--begin", "0", "--end", str(duration_s),
                    "--fcd-output", "fcd.xml", "--fcd-output.acceleration", "true",
                    "--precision", "4", "--no-step-log", "true", "--collision.action", "warn"],
                   cwd=work, check=True, env=sumo_env(), stdout=subprocess.DEVNULL)
    rows = {}
    for step in ET.parse(os.path.join(work, "fcd.xml")).getroot().iter("timestep"):
        t = round(float(step.get("time")), 1)
        cars = {v.get("id"): v for v in step.iter("vehicle")}
        if "lead" in cars and "ego" in cars:
            lead, ego = cars["lead"], cars["ego"]
            lead_x, ego_x = float(lead.get("pos")), float(ego.get("pos"))
            rows[t] = {"lead_speed": float(lead.get("speed")), "ego_speed": float(ego.get("speed")),
                       "gap": lead_x - LENGTH_M - ego_x}
    return rows


def run_satsim(binary, work, duration_s, gap_m, sumo_rows):
    trace = os.path.join(work, "lead.csv")
    with open(trace, "w", encoding="utf-8") as f:
        f.write("time_s,speed_mps\n")
        for t in sorted(sumo_rows):
            f.write(f"{t:.1f},{sumo_rows[t]['lead_speed']:.4f}\n")
    args = [binary, "--lead-trace", trace, "--duration-s", str(duration_s), "--initial-gap-m", repr(gap_m),
            "--initial-speed-mps", str(SPEED0_MPS), "--every", "12"]
    for key in ("a", "b", "s0", "T", "delta", "v0"):
        args += ["--" + key, str(IDM[key])]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    rows = {}
    for r in csv.DictReader(io.StringIO(out)):
        rows[round(float(r["time_s"]), 1)] = {"lead_speed": float(r["lead_speed_mps"]),
                                             "ego_speed": float(r["ego_speed_mps"]), "gap": float(r["gap_m"])}
    return rows


def rms(xs):
    return math.sqrt(sum(x * x for x in xs) / len(xs))


def find_binary(explicit):
    if explicit:
        return explicit
    here = os.path.dirname(os.path.abspath(__file__))
    hits = sorted(glob.glob(os.path.join(here, "..", "..", "build*", "bench", "sumo_trace")))
    if not hits:
        sys.exit("compare.py: build the sumo_trace target first or pass --sumo-trace PATH")
    return hits[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sumo-trace", default="")
    ap.add_argument("--duration-s", type=float, default=120.0)
    ap.add_argument("--keep", default="", help="keep the work files in this folder")
    opts = ap.parse_args()
    if shutil.which("sumo") is None or shutil.which("netconvert") is None:
        sys.exit("compare.py: sumo and netconvert are needed (apt-get install -y sumo)")
    binary = find_binary(opts.sumo_trace)
    work = opts.keep or tempfile.mkdtemp(prefix="sumo_compare_")
    os.makedirs(work, exist_ok=True)
    gap_m = equilibrium_gap_m(SPEED0_MPS)
    sumo = run_sumo(work, opts.duration_s, gap_m)
    ours = run_satsim(binary, work, opts.duration_s, gap_m, sumo)
    times = sorted(t for t in sumo if t in ours)
    d_gap = [ours[t]["gap"] - sumo[t]["gap"] for t in times]
    d_speed = [ours[t]["ego_speed"] - sumo[t]["ego_speed"] for t in times]
    d_lead = [ours[t]["lead_speed"] - sumo[t]["lead_speed"] for t in times]
    print(f"samples: {len(times)} (every 0.1 s, {times[0]:.1f}-{times[-1]:.1f} s); lead limits {LIMITS}")
    print(f"IDM: {IDM}; initial gap {gap_m:.2f} m at {SPEED0_MPS} m/s")
    print(f"lead speed RMS difference (tracking of the SUMO leader): {rms(d_lead):.3f} m/s")
    print(f"ego speed RMS difference: {rms(d_speed):.3f} m/s (max {max(map(abs, d_speed)):.3f})")
    print(f"gap RMS difference:       {rms(d_gap):.3f} m (max {max(map(abs, d_gap)):.3f})")
    print(f"min gap: satsim {min(ours[t]['gap'] for t in times):.2f} m, "
          f"sumo {min(sumo[t]['gap'] for t in times):.2f} m")
    if not opts.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
