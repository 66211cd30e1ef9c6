#!/usr/bin/env python3
"""Read a recording with sqlite3 and numpy.frombuffer and redraw the thesis' Fig. 6.5: the mean
range profile at each known distance, normalised by the highest echo, with the true range.

    python3 response_image.py run.radrec --reflector-x 3.0 [--out fig-6-5.png]

The true range of a frame is the reflector's x minus the sensor's recorded pose x (the frames of
range_sweep.py). Prints the measured range at each distance (the bin of the highest response,
as in the thesis) and the error's mean and standard deviation (the thesis' Fig. 6.6: +0.035 m,
0.194 m on the real sensor).
"""
import argparse
import json
import sqlite3

import numpy as np

from radarvisa import range_profile_db


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("recording")
    p.add_argument("--reflector-x", type=float, default=3.0, help="the reflector's x in the scene (m)")
    p.add_argument("--min-range", type=float, default=0.9, help="nearest usable range (m), thesis 6.2")
    p.add_argument("--max-range", type=float, default=float("inf"),
                   help="farthest range searched for the target (m): walls behind it may echo more")
    p.add_argument("--settle", type=int, default=3, help="frames dropped after each move")
    p.add_argument("--out", help="write the image to this PNG")
    args = p.parse_args()

    db = sqlite3.connect(f"file:{args.recording}?mode=ro", uri=True)
    bin_m = json.loads(db.execute("SELECT derived_json FROM configs ORDER BY config_id DESC").fetchone()[0])["bin_m"]
    rows = db.execute("SELECT x, payload FROM frames WHERE kind = 0 AND x IS NOT NULL ORDER BY idx").fetchall()
    print(f"{len(rows)} IF frames with a pose, bin {bin_m:.4f} m")

    # Consecutive frames at one pose form one distance; the first few may predate the move.
    groups = []  # (true range, [profiles])
    last_x = None
    for x, payload in rows:
        if x != last_x:
            groups.append((round(args.reflector_x - x, 4), []))
            last_x, skip = x, args.settle
        if skip > 0:
            skip -= 1
            continue
        codes = np.frombuffer(payload, dtype="<i2")
        groups[-1][1].append(10 ** (range_profile_db(codes) / 10))
    groups = [(r, np.mean(p, axis=0)) for r, p in groups if p]
    true_ranges = np.array([r for r, _ in groups])
    image = 10 * np.log10(np.stack([p for _, p in groups]))
    image -= image.max()  # normalised by the highest registered echo
    ranges = np.arange(image.shape[1]) * bin_m

    usable = (ranges >= args.min_range) & (ranges <= args.max_range)
    measured = ranges[usable][np.argmax(image[:, usable], axis=1)]
    for t, m in zip(true_ranges, measured):
        print(f"true {t:.2f} m  measured {m:.2f} m")
    in_range = true_ranges >= args.min_range
    errors = measured[in_range] - true_ranges[in_range]
    print(f"distances {len(groups)}, error mean {errors.mean():+.3f} m, std {errors.std():.3f} m "
          f"(true range >= {args.min_range} m)")

    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        order = np.argsort(true_ranges)
        plt.imshow(image[order], aspect="auto", origin="lower", cmap="viridis", vmin=-40, vmax=0,
                   extent=[0, ranges[-1] + bin_m, true_ranges[order][0], true_ranges[order][-1]])
        plt.plot(true_ranges[order], true_ranges[order], color="k")
        plt.xlim(0, max(4.0, true_ranges.max() + 1))
        plt.xlabel("range bin (m)")
        plt.ylabel("true range (m)")
        plt.colorbar(label="echo, dB below the highest")
        plt.title("Responses for a target at known distance (cf. thesis Fig. 6.5)")
        plt.savefig(args.out, dpi=100)
        print("wrote", args.out)


if __name__ == "__main__":
    main()
