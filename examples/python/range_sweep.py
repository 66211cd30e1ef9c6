#!/usr/bin/env python3
"""Step the simulated sensor towards a reflector, the thesis' range-accuracy experiment (6.2):
at each distance the sensor waits while frames are taken (record them with radar-record).

    python3 range_sweep.py --connect 127.0.0.1:5025 --reflector 3.0,0.0,1.3 --from 2.5 --to 0.5 --step 0.1

Each frame carries the sensor's pose (POSE), so the recording knows every frame's true range.
"""
import argparse
import time

import numpy as np

from radarvisa import check_errors, open_radar


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--connect", required=True, help="HOST:PORT of lambda-radard (sim backend)")
    p.add_argument("--token-file")
    p.add_argument("--reflector", default="3.0,0.0,1.3", help="x,y,z of the scene's reflector (m)")
    p.add_argument("--from", dest="start", type=float, default=2.5, help="first true range (m)")
    p.add_argument("--to", dest="stop", type=float, default=0.5, help="last true range (m)")
    p.add_argument("--step", type=float, default=0.1, help="range step (m)")
    p.add_argument("--dwell", type=float, default=0.3, help="seconds at each distance")
    args = p.parse_args()

    rx, ry, rz = (float(v) for v in args.reflector.split(","))
    radar = open_radar(args.connect, args.token_file)
    count = int(round(abs(args.stop - args.start) / args.step)) + 1
    for true_range in np.linspace(args.start, args.stop, count):
        x = rx - true_range  # the sensor on the reflector's line, facing it (heading 0 = +x)
        radar.write(f"SIM:SENS {x:.4f},{ry:.4f},{rz:.4f},0;:POSE {x:.4f},{ry:.4f},{rz:.4f},0")
        check_errors(radar)
        time.sleep(args.dwell)
    print(f"swept {count} distances from {args.start:.2f} m to {args.stop:.2f} m")


if __name__ == "__main__":
    main()
