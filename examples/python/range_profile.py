#!/usr/bin/env python3
"""Connect to lambda-radard, configure it, fetch IF frames and plot the averaged range profile.

    python3 range_profile.py --connect 127.0.0.1:5025 [--token-file F] [--frames 20] [--plot profile.png]

Prints the server's identity, the configuration, and the strongest echo's range.
"""
import argparse
import json

import numpy as np

from radarvisa import check_errors, fetch_if, open_radar, range_profile_db


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--connect", required=True, help="HOST:PORT of lambda-radard")
    p.add_argument("--token-file", help="the server's token (first line)")
    p.add_argument("--frames", type=int, default=20, help="IF frames to average")
    p.add_argument("--min-range", type=float, default=0.9,
                   help="ignore echoes nearer than this (m): the front end's 1 kHz high-pass (thesis 6.2)")
    p.add_argument("--max-range", type=float, default=float("inf"), help="ignore echoes farther than this (m)")
    p.add_argument("--plot", help="write the range profile to this PNG")
    args = p.parse_args()

    radar = open_radar(args.connect, args.token_file)
    print("connected to", radar.query("*IDN?"))
    # The thesis' range-accuracy set-up: 250 MHz sweep, 288 samples (3 ramps), Hann window.
    radar.write("CONF:DDS:BWID 250e6;:CONF:ADC:SAMP 288;:CONF:PROC:WIND HANN")
    check_errors(radar)
    derived = json.loads(radar.query("CONF:DER?"))
    bin_m = derived["bin_m"]
    print(f"bin {bin_m:.4f} m")

    radar.write("INIT:CONT ON")
    seq, codes = fetch_if(radar, 0)
    power = np.zeros(len(codes) // 2 + 1)
    for _ in range(args.frames):
        seq, codes = fetch_if(radar, seq)
        power += 10 ** (range_profile_db(codes) / 10)
    radar.write("INIT:CONT OFF")
    profile = 10 * np.log10(power / args.frames)
    ranges = np.arange(len(profile)) * bin_m

    valid = (ranges >= args.min_range) & (ranges <= args.max_range)
    peak = np.flatnonzero(valid)[np.argmax(profile[valid])]
    print(f"frames {args.frames}, last seq {seq}")
    print(f"strongest echo at {ranges[peak]:.2f} m, {profile[peak]:.1f} dBFS")

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        plt.plot(ranges, profile)
        plt.axvline(ranges[peak], color="k", linestyle=":")
        plt.xlabel("range (m)")
        plt.ylabel("power (dBFS)")
        plt.title(f"range profile, mean of {args.frames} frames")
        plt.savefig(args.plot, dpi=100)
        print("wrote", args.plot)


if __name__ == "__main__":
    main()
