#!/usr/bin/python3
"""A stand-in for Pupil Capture for the eye-tracker tests: Pupil Remote (ZMQ REP) on --port,
data on a PUB socket at a port of its own (what SUB_PORT answers), scripted gaze and pupil data
on its own clock.

  pupil_standin.py --port P [--rate HZ] [--start-clock S] [--clock-error E] [--bad-sub-port]
                    [--confidence C] [--refuse SUBJECT] [--calibration-result successful|failed|none]
                    [--plugin NAME]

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
--confidence C: the pupil data's confidence (default 0.9).

Notifications (two frames: "notify.<subject>", msgpack dictionary) are answered "Notification
received." (--refuse SUBJECT: "Notification could not be processed." for that subject) and
checked as Pupil Capture's HMD calibration plugin (--plugin, default HMD_Calibration) needs them,
in hmd-eyes' order: start_plugin {name, args}, calibration.should_start {hmd_video_frame_size
[w, h], outlier_threshold}, calibration.add_ref_data {ref_data: [{norm_pos [x, y] in 0..1, mm_pos
[x, y, z > 0], timestamp (this clock, not in the future, in order), id 0 and 1 for each time}]},
calibration.should_stop after at least 9 add_ref_data. Printed:
  notify <subject> refs <n> latency <s: this clock's now - newest time stamp, or nan>
         [name <plugin> | frame [w,h] threshold <px>]   for start_plugin / should_start
  calibration error <what is wrong>        at the first violation (the calibration is then void)
  calibration ok <add_ref_data count> <reference entries>     at should_stop when all was right
Then, unless --calibration-result none, notify.calibration.successful (or .failed with a reason)
is published on the data port, as Pupil does.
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
ap.add_argument("--confidence", type=float, default=0.9)
ap.add_argument("--refuse", default="")
ap.add_argument("--calibration-result", default="successful", choices=["successful", "failed", "none"])
ap.add_argument("--plugin", default="HMD_Calibration")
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


pub_lock = threading.Lock()


def publish(topic, d):
    with pub_lock:
        pub.send_multipart([topic.encode(), msgpack.packb(d, use_bin_type=True)])


def number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


class CalibrationCheck:
    """hmd-eyes' sequence and payloads; `step` is what has been seen so far."""

    def __init__(self):
        self.step, self.error, self.batches, self.entries, self.last_time = "idle", None, 0, 0, -1e300

    def fail(self, why):
        if self.error is None:
            self.error = why
            say(f"calibration error {why}")

    def refs(self, refs):
        if not isinstance(refs, list) or not refs:
            return self.fail("add_ref_data without a ref_data list")
        times = {}
        for r in refs:
            if not isinstance(r, dict):
                return self.fail("a ref_data entry is not a dictionary")
            n, mm, t, eye = r.get("norm_pos"), r.get("mm_pos"), r.get("timestamp"), r.get("id")
            if not (isinstance(n, list) and len(n) == 2 and all(number(v) and 0 <= v <= 1 for v in n)):
                return self.fail(f"norm_pos {n!r} is not two numbers in 0..1")
            if not (isinstance(mm, list) and len(mm) == 3 and all(number(v) for v in mm) and mm[2] > 0):
                return self.fail(f"mm_pos {mm!r} is not three numbers ahead of the eye")
            if not number(t) or t > clock() + 0.05:
                return self.fail(f"timestamp {t!r} is not a time of this clock up to now ({clock():.3f})")
            if t < self.last_time - 1e-9:
                return self.fail(f"timestamp {t} goes back in time")
            if eye not in (0, 1):
                return self.fail(f"id {eye!r} is not an eye (0 or 1)")
            times.setdefault(t, set()).add(eye)
        if any(eyes != {0, 1} for eyes in times.values()):
            return self.fail("a reference time without an entry for each eye")
        self.last_time = max(times)
        self.batches += 1
        self.entries += len(refs)

    def take(self, subject, d):
        if subject == "start_plugin":
            if d.get("name") != a.plugin or not isinstance(d.get("args", {}), dict):
                return self.fail(f"start_plugin {d.get('name')!r} is not {a.plugin}")
            self.__init__()
            self.step = "plugin"
        elif subject == "calibration.should_start":
            if self.step != "plugin":
                return self.fail("should_start before start_plugin")
            size, threshold = d.get("hmd_video_frame_size"), d.get("outlier_threshold")
            if not (isinstance(size, list) and len(size) == 2 and all(number(v) and v > 0 for v in size)):
                return self.fail(f"hmd_video_frame_size {size!r} is not [w, h]")
            if not (number(threshold) and threshold > 0):
                return self.fail(f"outlier_threshold {threshold!r} is not a positive number")
            self.step = "started"
        elif subject == "calibration.add_ref_data":
            if self.step != "started":
                return self.fail("add_ref_data outside should_start .. should_stop")
            self.refs(d.get("ref_data"))
        elif subject == "calibration.should_stop":
            if self.step != "started":
                return self.fail("should_stop without should_start")
            if self.batches < 9:
                return self.fail(f"should_stop after {self.batches} add_ref_data (one per target: 9)")
            self.step = "stopped"
            if self.error is None:
                say(f"calibration ok {self.batches} {self.entries}")
            if a.calibration_result == "successful":
                publish("notify.calibration.successful", {"subject": "calibration.successful", "method": "stand-in"})
            elif a.calibration_result == "failed":
                publish("notify.calibration.failed", {"subject": "calibration.failed",
                                                      "reason": "Not enough ref point or pupil data available for calibration."})


check = CalibrationCheck()


def notification(parts):
    subject = parts[0].decode()[len("notify."):]
    try:
        d = msgpack.unpackb(parts[1], raw=False) if len(parts) == 2 else None
    except Exception:
        d = None
    if not isinstance(d, dict) or d.get("subject") != subject:
        check.fail(f"notify.{subject}: the payload is not a dictionary with its subject")
        d = {}
    refs = d.get("ref_data") or []
    newest = max((r.get("timestamp") for r in refs if isinstance(r, dict) and number(r.get("timestamp"))), default=None)
    latency = repr(clock() - newest) if newest is not None else "nan"
    detail = ""
    if subject == "start_plugin":
        detail = f" name {d.get('name')}"
    elif subject == "calibration.should_start":
        detail = f" frame {d.get('hmd_video_frame_size')!r} threshold {d.get('outlier_threshold')!r}".replace(", ", ",")
    say(f"notify {subject} refs {len(refs) if isinstance(refs, list) else 0} latency {latency}{detail}")
    if subject == a.refuse:
        return "Notification could not be processed."
    check.take(subject, d)
    return "Notification received."


def remote():
    while True:
        parts = rep.recv_multipart()
        if parts[0].startswith(b"notify."):
            rep.send_string(notification(parts))
            continue
        msg = parts[0].decode()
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
        {"topic": "pupil.0.2d", "id": 0, "timestamp": t, "confidence": a.confidence, "diameter": 40.0},
        {"topic": "pupil.0.3d", "id": 0, "timestamp": t, "confidence": a.confidence, "diameter": 40.0, "diameter_3d": 3.5},
        {"topic": "pupil.1.2d", "id": 1, "timestamp": t, "confidence": a.confidence, "diameter": 45.0},
        g,
    ]
    for d in frames:
        publish(d["topic"], d)
    n += 1
    time.sleep(max(0.0, start + n / a.rate - time.monotonic()))
