"""Shared by the examples: open lambda-radard with PyVISA (pyvisa-py, no vendor VISA) and read
its RLF1 frames (docs/protocol.md, "Frames")."""
import struct

import numpy as np
import pyvisa


def open_radar(address, token_file=None):
    """HOST:PORT of a lambda-radard -> a PyVISA resource, authenticated when a token is given."""
    host, port = address.rsplit(":", 1)
    rm = pyvisa.ResourceManager("@py")
    radar = rm.open_resource(f"TCPIP::{host}::{port}::SOCKET", read_termination="\n",
                             write_termination="\n", timeout=10000)
    if token_file:
        with open(token_file) as f:
            token = f.readline().strip()
        radar.write(f'SYST:AUTH "{token}"')
    return radar


def check_errors(radar):
    """Raises if the server queued an error for the commands sent so far."""
    answer = radar.query("SYST:ERR?")
    if not answer.startswith("0,"):
        raise RuntimeError(f"lambda-radard: {answer}")


def parse_frame(block):
    """One RLF1 frame (bytes) -> (seq, kind, payload as a NumPy array, pose x, y, z, heading)."""
    magic, header_size, seq = struct.unpack_from("<4sIQ", block, 0)
    if magic != b"RLF1":
        raise ValueError(f"not an RLF1 frame: magic {magic!r}")
    kind, count = struct.unpack_from("<II", block, 24)
    pose = struct.unpack_from("<4f", block, 48)
    dtype = "<i2" if kind == 0 else "<f4"
    return seq, kind, np.frombuffer(block, dtype=dtype, count=count, offset=header_size), pose


def fetch_if(radar, after_seq):
    """The oldest IF frame with seq > after_seq (waits for it): (seq, codes)."""
    block = radar.query_binary_values(f"FETC:IF? {after_seq}", datatype="B", container=bytes)
    seq, _, codes, _ = parse_frame(block)
    return seq, codes


def range_profile_db(codes):
    """IF codes of one capture -> power per range bin in dBFS, the way the thesis processes a
    whole capture: DC removed, Hann window, FFT; a full-scale sine at a bin centre reads 0 dB."""
    x = codes.astype(np.float64) - codes.mean()
    w = np.hanning(len(x))
    spectrum = np.fft.rfft(x * w) / (w.sum() / 2) / 2048.0
    return 20 * np.log10(np.abs(spectrum) + 1e-12)
