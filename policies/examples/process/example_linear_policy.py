#!/usr/bin/env python3
"""Example process plug-in: the "example linear policy" of docs/observation.md over the
stdin/stdout wire protocol, in plain Python 3 (standard library only, no numpy).

    unipoint policy info "process:python3 policies/examples/process/example_linear_policy.py"

--fault nan|shape|crash|hang makes it misbehave on its first act request, for the harness's
fault-handling tests. Protocol (little-endian, documented in docs/observation.md):
  hello  (plug-in -> host): b"UPPL", u32 protocol 1, u32 obs spec 1, u32 field mask,
                            i32 num_tokens, i32 action_dim
  ACT    (host -> plug-in): u32 1, u32 batch, then per requested field (ascending id):
                            u32 ndim, ndim x u32 dims, float32 data
         (plug-in -> host): u32 0, u32 batch, u32 action_dim, float32 actions
                         or u32 1, u32 length, utf-8 message
  RESET  (host -> plug-in): u32 2, u32 count, count x i32 env ids; reply u32 0
  CLOSE  (host -> plug-in): u32 3; the plug-in exits
"""
import argparse
import array
import os
import struct
import sys
import time

PROPRIO, HISTORY, ACTIONS, IN = 75, 5, 23, 78
FIELDS = (1 << 0) | (1 << 1)  # proprio_history, command

W = [[((7 * j + 3 * i) % 17 - 8) / 64.0 for i in range(IN)] for j in range(ACTIONS)]
B = [(j - 11) / 32.0 for j in range(ACTIONS)]


def f32(x):
    """Round a Python float (double) to float32, as the C example accumulates."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def read_exact(stream, n):
    data = b""
    while len(data) < n:
        chunk = stream.read(n - len(data))
        if not chunk:
            sys.exit(0)  # host went away
        data += chunk
    return data


def read_u32(stream):
    return struct.unpack("<I", read_exact(stream, 4))[0]


def read_tensor(stream):
    ndim = read_u32(stream)
    dims = struct.unpack("<%dI" % ndim, read_exact(stream, 4 * ndim))
    n = 1
    for d in dims:
        n *= d
    values = array.array("f")
    values.frombytes(read_exact(stream, 4 * n))
    if sys.byteorder != "little":
        values.byteswap()
    return dims, values


def act(hist, cmd, batch):
    out = array.array("f")
    for b in range(batch):
        base = (b * HISTORY + HISTORY - 1) * PROPRIO
        x = list(hist[base:base + PROPRIO]) + list(cmd[b * 3:b * 3 + 3])
        for j in range(ACTIONS):
            # float32 accumulation in the C example's order, so results match bit for bit
            acc = f32(B[j])
            row = W[j]
            for i in range(IN):
                acc = f32(acc + f32(row[i] * x[i]))
            out.append(max(-1.0, min(1.0, acc)))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fault", choices=["none", "nan", "shape", "crash", "hang"],
                        default="none")
    args = parser.parse_args()
    inp, out = sys.stdin.buffer, sys.stdout.buffer
    out.write(b"UPPL" + struct.pack("<IIIii", 1, 1, FIELDS, 0, ACTIONS))
    out.flush()
    while True:
        op = read_u32(inp)
        if op == 3:
            return
        if op == 2:
            count = read_u32(inp)
            read_exact(inp, 4 * count)
            out.write(struct.pack("<I", 0))
            out.flush()
            continue
        if op != 1:
            msg = ("unknown opcode %d" % op).encode()
            out.write(struct.pack("<II", 1, len(msg)) + msg)
            out.flush()
            return
        batch = read_u32(inp)
        _, hist = read_tensor(inp)
        _, cmd = read_tensor(inp)
        if args.fault == "crash":
            os.abort()
        if args.fault == "hang":
            time.sleep(3600)
        actions = act(hist, cmd, batch)
        per_env = ACTIONS
        if args.fault == "nan":
            actions[0] = float("nan")
        if args.fault == "shape":
            per_env = ACTIONS - 1
            actions = actions[:batch * per_env]
        if sys.byteorder != "little":
            actions.byteswap()
        out.write(struct.pack("<III", 0, batch, per_env) + actions.tobytes())
        out.flush()


if __name__ == "__main__":
    main()
