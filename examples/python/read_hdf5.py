#!/usr/bin/env python3
"""Read radar-export's HDF5 file with h5py: the datasets, the configuration attributes, and the
range profile of the frames (docs/recording-format.md, "Exports").

    radar-export --recording run.radrec --format hdf5 --out run.h5
    python3 read_hdf5.py run.h5 [--shape if_288]
"""
import argparse

import h5py
import numpy as np

from radarvisa import range_profile_db


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("file")
    p.add_argument("--shape", default="if_288", help="the shape group: if_<count> or spectrum_<count>")
    p.add_argument("--min-range", type=float, default=0.9)
    args = p.parse_args()

    with h5py.File(args.file, "r") as f:
        idn = f.attrs["idn"]
        idn = idn.decode() if isinstance(idn, bytes) else idn  # h5py gives fixed-length strings as bytes
        print("session:", idn, "frames", int(f.attrs["frames"]))
        group = f[args.shape]
        payload = group["payload"][()]          # frames x samples, int16
        seq = group["seq"][()]
        pose = group["pose"][()]                # frames x 4: x, y, z, heading (NaN unknown)
        config_id = int(group["config_id"][0])
        derived = f[f"configs/config_{config_id}/derived"]
        bin_m = float(derived.attrs["bin_m"])
        print(f"{args.shape}: {payload.shape[0]} frames x {payload.shape[1]} samples, seq {seq[0]}..{seq[-1]}, "
              f"config {config_id}, bin {bin_m:.4f} m")
        print(f"poses known for {int(np.sum(~np.isnan(pose[:, 0])))} frames")

    power = np.mean([10 ** (range_profile_db(codes) / 10) for codes in payload], axis=0)
    ranges = np.arange(len(power)) * bin_m
    usable = np.flatnonzero(ranges >= args.min_range)
    peak = usable[np.argmax(power[usable])]
    print(f"strongest echo of the mean profile at {ranges[peak]:.2f} m")


if __name__ == "__main__":
    main()
