#!/usr/bin/python3
"""A stand-in for Pupil Capture for the eye-tracker tests: Pupil Remote (ZMQ REP) on --port,
data on a PUB socket at a port of its own (what SUB_PORT answers), scripted gaze and pupil data
on its own clock.

  pupil_standin.py --port P [--rate HZ] [--start-clock S] [--clock-error E] [--bad-sub-port]

Clock: starts at S (default 5000: far from any session clock); "T x" sets it to x + E, so E is
an error of the sync that the client must measure with "t" and take out. Printed, one line each,
flushed:
  ready <port> <pub port>
  cmd <command> [mono <CLOCK_MONOTONIC s when T took effect>]
Scripted data, RATE Hz (default 120):
  gaze.3d.01.   fixations of 0.5 s cycling (0.3, 0.3), (0.7, 0.6), (0.5, 0.8), +-0.002 jitter,
                confidence 0.95, gaze_point_3d on every other sample
  pupil.0.2d / pupil.0.3d  eye 0: both per frame (same time stamp), diameter 40 px,
                diameter_3d 3.5 mm on the 3d one
  pupil.1.2d    eye 1: 2D only, diameter 45 px
--bad-sub-port answers SUB_PORT with "hello" (not Pupil Remote).
"""
import argparse, sys, threading, time

import msgpack
import zmq

ap = argparse.ArgumentParser()
ap.add_argument("--port", type=int, required=True)
ap.add_argument("--rate", type=float, default=120.0)
ap.add_argument("--start-clock", type=float, default=5000.0)
ap.add_argument("--clock-error", type=float, default=0.0)
ap.add_argument("--bad-sub-port", action="store_true")
a = ap.parse_args()

ctx = zmq.Context()
rep = ctx.socket(zmq.REP)
rep.setsockopt(zmq.LINGER, 0)
rep.bind(f"tcp://127.0.0.1:{a.port}")
pub = ctx.socket(zmq.PUB)
pub.setsockopt(zmq.LINGER, 0)
pub_port = pub.bind_to_random_port("tcp://127.0.0.1")

lock = threading.Lock()
base = [time.monotonic(), a.start_clock]  # clock = base[1] + (monotonic - base[0])


def clock(mono=None):
    with lock:
        return base[1] + ((time.monotonic() if mono is None else mono) - base[0])


def say(line):
    sys.stdout.write(line + "\n")
    sys.stdout.flush()


def remote():
    while True:
        msg = rep.recv_string()
        extra = ""
        if msg == "SUB_PORT":
            rep.send_string("hello" if a.bad_sub_port else str(pub_port))
        elif msg == "PUB_PORT":
            rep.send_string(str(pub_port))
        elif msg == "t":
            rep.send_string(repr(clock()))
        elif msg.startswith("T "):
            mono = time.monotonic()
            with lock:
                base[0], base[1] = mono, float(msg[2:]) + a.clock_error
            extra = f" mono {mono!r}"
            rep.send_string("Timesync successful.")
        elif msg.startswith("R") or msg == "r":
            rep.send_string("OK")
        else:
            rep.send_string("Unknown command.")
        say(f"cmd {msg}{extra}")


threading.Thread(target=remote, daemon=True).start()
say(f"ready {a.port} {pub_port}")

targets = [(0.3, 0.3), (0.7, 0.6), (0.5, 0.8)]
n = 0
start = time.monotonic()
while True:
    mono = time.monotonic()
    t = clock(mono)
    x, y = targets[int((mono - start) / 0.5) % len(targets)]
    jitter = 0.002 * ((n * 7919) % 5 - 2) / 2
    g = {"topic": "gaze.3d.01.", "norm_pos": [x + jitter, y - jitter], "confidence": 0.95, "timestamp": t}
    if n % 2 == 0:
        g["gaze_point_3d"] = [10.0 * x, 10.0 * y, 500.0]
    frames = [
        {"topic": "pupil.0.2d", "id": 0, "timestamp": t, "confidence": 0.9, "diameter": 40.0},
        {"topic": "pupil.0.3d", "id": 0, "timestamp": t, "confidence": 0.9, "diameter": 40.0, "diameter_3d": 3.5},
        {"topic": "pupil.1.2d", "id": 1, "timestamp": t, "confidence": 0.9, "diameter": 45.0},
        g,
    ]
    for d in frames:
        pub.send_multipart([d["topic"].encode(), msgpack.packb(d, use_bin_type=True)])
    n += 1
    time.sleep(max(0.0, start + n / a.rate - time.monotonic()))
