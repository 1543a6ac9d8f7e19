#!/usr/bin/python3
"""h5py's view of FIVRS recordings (INTERFACES.md "Recording (HDF5)").

  check_recording.py --writer TEST_BINARY    runs TEST_BINARY --write-sample DIR (7 s, 3-s batches)
                                             and checks names, shapes, dtypes and /metadata
  check_recording.py --killed DIR --min-seconds S
                                             a recording whose writer was SIGKILLed: every file
                                             opens (normally or swmr=True), poses reach S seconds
  check_recording.py --gaze-writer TEST_BINARY [--cli FIVRS_CLI]
                                             runs TEST_BINARY --write-sample DIR (3.5 s of gaze,
                                             1-s batches): /gaze_data in every file, each sample
                                             in the file of its time; FIVRS_CLI metrics DIR --json
                                             has the gaze object
  check_recording.py --vision-writer TEST_BINARY [--cli FIVRS_CLI]
                                             runs TEST_BINARY --write-sample DIR (4.5 s, 1-s
                                             batches, 64x48 cameras until 4 s): /vision_data in
                                             every file with INTERFACES.md's shapes, each frame in
                                             the file of its time; FIVRS_CLI metrics DIR --json
                                             names fixation segments and has dwell_s per segment
Prints what is wrong and exits 1, or exits 0.
"""
import argparse, glob, os, subprocess, sys, tempfile

import h5py
import numpy as np

PD = "physics_data/intermittent_data/"
POSES = "physics_data/continuous_data/high_frequency_poses/"
# dataset -> (dtype kind and size, trailing shape)
SCHEMA = {
    PD + "voxels_removed/voxel_removed": ("i4", (3,)),
    PD + "voxels_removed/voxel_label": ("i4", ()),
    PD + "voxels_removed/voxel_color": ("u1", (4,)),
    PD + "voxels_removed/voxel_layer": ("i4", ()),
    PD + "voxels_removed/voxel_time_stamp": ("f8", ()),
    PD + "voxels_removed/event_index": ("u8", ()),
    PD + "voxels_restored/voxel_restored": ("i4", (3,)),
    PD + "voxels_restored/voxel_label": ("i4", ()),
    PD + "voxels_restored/voxel_layer": ("i4", ()),
    PD + "voxels_restored/time_stamp": ("f8", ()),
    PD + "voxels_restored/removals_before": ("u8", ()),
    PD + "burr_change/burr_size": ("f8", ()),
    PD + "burr_change/burr_type": ("S", ()),
    PD + "burr_change/time_stamp": ("f8", ()),
    PD + "drill_force_feedback/wrench": ("f8", (6,)),
    PD + "drill_force_feedback/time_stamp": ("f8", ()),
    PD + "events/time_stamp": ("f8", ()),
    PD + "events/kind": ("S", ()),
    PD + "events/value": ("S", ()),
    PD + "events/value_number": ("f8", ()),
}
for obj in ("drill", "burr", "camera"):
    SCHEMA[POSES + obj + "_pose/time_stamp"] = ("f8", ())
    SCHEMA[POSES + obj + "_pose/pose"] = ("f8", (7,))
GROUPS = {}  # group -> datasets, all of one length
for name in SCHEMA:
    GROUPS.setdefault(name.rsplit("/", 1)[0], []).append(name)
# /gaze_data, when the session had an eye tracker (diameter_is_mm is an extension).
GAZE = {"gaze_data/gaze/time_stamp": ("f8", ()), "gaze_data/gaze/norm_pos": ("f8", (2,)),
        "gaze_data/gaze/confidence": ("f8", ()), "gaze_data/gaze/gaze_point_3d": ("f8", (3,))}
for eye in (0, 1):
    for n, spec in (("time_stamp", ("f8", ())), ("diameter", ("f8", ())), ("confidence", ("f8", ())),
                    ("diameter_is_mm", ("u1", ()))):
        GAZE[f"gaze_data/pupil_{eye}/{n}"] = spec
# /vision_data, when the session recorded its cameras: name -> (dtype, rank); H and W are the
# cameras' (one per file), RGB images end in 3.
VISION = "vision_data/continuous_data/"
VISION_SPEC = {"l_img": ("u1", 4), "r_img": ("u1", 4), "segm": ("u1", 4), "depth": ("f4", 3), "time": ("f8", 1)}
GAZE_GROUPS = {}
for name in GAZE:
    GAZE_GROUPS.setdefault(name.rsplit("/", 1)[0], []).append(name)

bad = []


def fail(msg):
    bad.append(msg)


def open_any(path):
    try:
        return h5py.File(path, "r")
    except Exception:
        return h5py.File(path, "r", swmr=True)


def as_str(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def check_file(path, expect_index=None):
    base = os.path.basename(path)
    with open_any(path) as h:
        m = h["metadata"].attrs
        for a in ("schema", "schema_version", "session_id", "file_index", "software_version", "created_utc",
                  "participant", "anatomy", "anatomy_sha256", "dims", "spacing_mm", "origin", "direction"):
            if a not in m: fail(f"{base}: /metadata has no attribute {a}")
        if as_str(m.get("schema", "")) != "fivrs-recording": fail(f"{base}: schema is {m.get('schema')!r}")
        if int(m.get("schema_version", 0)) != 1: fail(f"{base}: schema_version {m.get('schema_version')}")
        if expect_index is not None and int(m.get("file_index", -1)) != expect_index:
            fail(f"{base}: file_index {m.get('file_index')}, expected {expect_index}")
        if np.shape(m.get("dims")) != (3,) or np.shape(m.get("spacing_mm")) != (3,) or np.shape(m.get("direction")) != (3, 3):
            fail(f"{base}: dims/spacing_mm/direction shapes {np.shape(m.get('dims'))} {np.shape(m.get('spacing_mm'))} {np.shape(m.get('direction'))}")
        seg = h["metadata/segments"]
        if set(seg.dtype.names or ()) != {"label_value", "layer", "name", "colour", "critical"}:
            fail(f"{base}: /metadata/segments fields {seg.dtype.names}")
        schema = dict(SCHEMA, **(GAZE if "gaze_data" in h else {}))
        groups = dict(GROUPS, **(GAZE_GROUPS if "gaze_data" in h else {}))
        for name, (dtype, tail) in schema.items():
            if name not in h: fail(f"{base}: missing {name}"); continue
            d = h[name]
            kind = d.dtype.kind + ("" if dtype == "S" else str(d.dtype.itemsize))
            if kind != dtype: fail(f"{base}: {name} dtype {d.dtype}, expected {dtype}")
            if d.shape[1:] != tail: fail(f"{base}: {name} shape {d.shape}, expected (N,{tail})")
            if d.maxshape[0] is not None: fail(f"{base}: {name} is not extendable")
            if d.chunks is None: fail(f"{base}: {name} is not chunked")
        if "vision_data" in h: check_vision(h, base)
        for group, names in groups.items():
            lengths = {h[n].shape[0] for n in names if n in h}
            if len(lengths) > 1: fail(f"{base}: {group} datasets differ in length {sorted(lengths)}")
        out = {k: h[k][:] for k in schema if k in h}
        out["_session"] = as_str(m.get("session_id", ""))
        out["_segments"] = [as_str(n) for n in seg["name"]] if len(seg) else []
        return out


def check_vision(h, base):
    sizes = set()
    for name, (dtype, rank) in VISION_SPEC.items():
        if VISION + name not in h: fail(f"{base}: missing {VISION + name}"); continue
        d = h[VISION + name]
        if d.dtype.kind + str(d.dtype.itemsize) != dtype: fail(f"{base}: {name} dtype {d.dtype}, expected {dtype}")
        if len(d.shape) != rank: fail(f"{base}: {name} shape {d.shape}, expected rank {rank}"); continue
        if rank == 4 and d.shape[3] != 3: fail(f"{base}: {name} shape {d.shape}, expected (N,H,W,3)")
        if rank >= 3: sizes.add(d.shape[1:3])
        if d.maxshape[0] is not None or d.chunks is None: fail(f"{base}: {name} is not extendable and chunked")
    if len(sizes) > 1: fail(f"{base}: vision images differ in size {sorted(sizes)}")
    n = h[VISION + "time"].shape[0] if VISION + "time" in h else 0
    for name in ("l_img", "r_img", "segm", "depth"):
        # A camera that is off keeps its dataset empty; a kill can cut the last frame's time.
        rows = h[VISION + name].shape[0] if VISION + name in h else 0
        if rows not in (0, n, n + 1): fail(f"{base}: {name} has {rows} rows for {n} frame times")


def monotonic(t):
    return len(t) < 2 or bool(np.all(np.diff(t) >= 0))


def check_writer(binary):
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run([binary, "--write-sample", tmp], capture_output=True, text=True, timeout=120)
        if p.returncode: print(f"--write-sample failed ({p.returncode}): {p.stderr[-300:]}"); sys.exit(1)
        files = sorted(glob.glob(tmp + "/*.h5"))
        if [os.path.basename(f) for f in files] != [f"sample_{i:04d}.h5" for i in range(3)]:
            print(f"expected sample_0000..0002.h5, found {[os.path.basename(f) for f in files]}"); sys.exit(1)
        data = [check_file(f, i) for i, f in enumerate(files)]
        idx = np.concatenate([d[PD + "voxels_removed/event_index"] for d in data])
        if len(idx) == 0 or idx[0] != 0 or not np.all(np.diff(idx) == 1): fail("event_index is not 0,1,2,... across files")
        for i, d in enumerate(data):
            t = d[POSES + "drill_pose/time_stamp"]
            if len(t) == 0: fail(f"file {i}: no drill poses"); continue
            if not (3 * i <= t[0] and t[-1] < 3 * (i + 1)): fail(f"file {i}: poses from {t[0]} to {t[-1]}, expected [{3*i}, {3*(i+1)})")
            if not monotonic(t): fail(f"file {i}: drill_pose time_stamp goes back")
            q = d[POSES + "drill_pose/pose"][:, 3:]
            if not np.allclose(np.linalg.norm(q, axis=1), 1.0): fail(f"file {i}: quaternions are not unit")
            if len(d[POSES + "camera_pose/pose"]) != 0: fail(f"file {i}: camera_pose is not empty")
            b = d[PD + "burr_change/time_stamp"]
            if len(b) == 0 or b[0] != 3 * i: fail(f"file {i}: does not start with the mounted burr (burr_change at {b})")
        kinds = [k.decode() for d in data for k in d[PD + "events/kind"]]
        values = [v.decode() for d in data for v in d[PD + "events/value"]]
        if "warning_enter" not in kinds: fail(f"no warning_enter event in {kinds}")
        elif values[kinds.index("warning_enter")] != "Facial nerve": fail(f"warning value {values[kinds.index('warning_enter')]!r}")
        types = [v.decode() for d in data for v in d[PD + "burr_change/burr_type"]]
        if types[-1] != "diamond": fail(f"burr types {types}")
        if sum(len(d[PD + "voxels_restored/removals_before"]) for d in data) != 500: fail("expected 500 restored voxels")
        if data[0]["_segments"] != ["Bone", "Facial nerve"]: fail(f"segments {data[0]['_segments']}")
        return f"{len(files)} files, {len(idx)} removals"


def check_killed(folder, min_seconds):
    files = sorted(glob.glob(folder + "/*.h5"))
    if not files: print("no files"); sys.exit(1)
    last, idx = 0.0, []
    for f in files:
        try:
            d = check_file(f)
        except Exception as ex:
            fail(f"{os.path.basename(f)} does not open: {ex}"); continue
        t = d[POSES + "drill_pose/time_stamp"]
        if len(t): last = max(last, float(t[-1]))
        if not monotonic(t): fail(f"{os.path.basename(f)}: drill_pose time_stamp goes back (fill rows?)")
        idx.append(d[PD + "voxels_removed/event_index"])
    e = np.concatenate(idx) if idx else np.array([])
    if len(e) and (e[0] != 0 or not np.all(np.diff(e) == 1)): fail("event_index is not 0,1,2,... across files")
    if last < min_seconds: fail(f"poses end at {last:.2f} s, expected >= {min_seconds:.2f}")
    return f"{len(files)} files, poses to {last:.2f} s"


def check_gaze(binary, cli):
    import json
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run([binary, "--write-sample", tmp], capture_output=True, text=True, timeout=120)
        if p.returncode: print(f"--write-sample failed ({p.returncode}): {p.stderr[-300:]}"); sys.exit(1)
        files = sorted(glob.glob(tmp + "/*.h5"))
        if len(files) != 4: print(f"expected 4 files, found {[os.path.basename(f) for f in files]}"); sys.exit(1)
        total = 0
        for i, f in enumerate(files):
            d = check_file(f, i)
            t = d.get("gaze_data/gaze/time_stamp", np.array([]))
            total += len(t)
            if len(t) == 0: fail(f"file {i}: no gaze"); continue
            if not (i <= t[0] and t[-1] < i + 1): fail(f"file {i}: gaze from {t[0]} to {t[-1]}, expected [{i}, {i + 1})")
            if not monotonic(t): fail(f"file {i}: gaze time_stamp goes back")
            p3 = d["gaze_data/gaze/gaze_point_3d"]
            if not (np.isnan(p3[:, 0]).any() and np.isfinite(p3[:, 0]).any()): fail(f"file {i}: gaze_point_3d should be NaN on every other row")
            for eye, mm, value in ((0, 1, 3.5), (1, 0, 45.0)):
                dia = d[f"gaze_data/pupil_{eye}/diameter"]
                if len(dia) != len(t): fail(f"file {i}: pupil_{eye} has {len(dia)} rows, gaze {len(t)}")
                if not np.all(d[f"gaze_data/pupil_{eye}/diameter_is_mm"] == mm): fail(f"file {i}: pupil_{eye} unit flag")
                if len(dia) and abs(float(np.mean(dia)) - value) > 0.01: fail(f"file {i}: pupil_{eye} diameter {np.mean(dia)}")
        msg = f"{len(files)} files, {total} gaze samples"
        if cli:
            p = subprocess.run([cli, "metrics", tmp, "--json"], capture_output=True, text=True, timeout=120)
            if p.returncode: fail(f"fivrs-cli metrics failed ({p.returncode}): {p.stderr[-300:]}"); return msg
            g = json.loads(p.stdout).get("gaze")
            if not isinstance(g, dict): fail(f"fivrs-cli metrics --json has no gaze object: {p.stdout[:300]}"); return msg
            if g.get("samples") != total: fail(f"metrics gaze samples {g.get('samples')}, recorded {total}")
            fx = g.get("fixations", [])
            if len(fx) != 8 or any(set(f) != {"start", "duration", "position", "segment"} for f in fx):
                fail(f"metrics gaze fixations {fx[:3]}... ({len(fx)})")
            if len(g.get("blinks", [])) != 1: fail(f"metrics gaze blinks {g.get('blinks')}")
            if g.get("dwell_s") != {}: fail(f"dwell_s without a segmentation camera: {g.get('dwell_s')}")
            if set(g.get("pupil_diameter_mean", {})) != {"0", "1"}: fail(f"pupil_diameter_mean {g.get('pupil_diameter_mean')}")
            msg += f", metrics: {len(fx)} fixations"
        return msg


def check_vision_writer(binary, cli):
    import json
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run([binary, "--write-sample", tmp], capture_output=True, text=True, timeout=120)
        if p.returncode: print(f"--write-sample failed ({p.returncode}): {p.stderr[-300:]}"); sys.exit(1)
        files = sorted(glob.glob(tmp + "/*.h5"))
        if len(files) != 5: print(f"expected 5 files, found {[os.path.basename(f) for f in files]}"); sys.exit(1)
        frames = 0
        for i, f in enumerate(files):
            check_file(f, i)
            with open_any(f) as h:
                if "vision_data" not in h: fail(f"file {i}: no /vision_data"); continue
                t = h[VISION + "time"][:]
                frames += len(t)
                if len(t) != (10 if i < 4 else 0): fail(f"file {i}: {len(t)} frames, expected {10 if i < 4 else 0}")
                if len(t) and not (i <= t[0] and t[-1] < i + 1): fail(f"file {i}: frames from {t[0]} to {t[-1]}")
                for name in ("l_img", "r_img", "segm"):
                    if h[VISION + name].shape != (len(t), 48, 64, 3): fail(f"file {i}: {name} shape {h[VISION + name].shape}")
                if h[VISION + "depth"].shape != (len(t), 48, 64): fail(f"file {i}: depth shape {h[VISION + 'depth'].shape}")
                if len(t):
                    seg = h[VISION + "segm"][0]
                    colours = {tuple(c) for c in seg.reshape(-1, 3)}
                    if colours != {(0, 0, 0), (230, 217, 179), (255, 255, 0)}: fail(f"file {i}: segm colours {sorted(colours)}")
                    if tuple(seg[-1, 0]) != (0, 0, 0) or tuple(seg[0, 0]) == (0, 0, 0):
                        fail(f"file {i}: segm row 0 should be the top of the view (segments), the last row black")
        msg = f"{len(files)} files, {frames} frames"
        if cli:
            p = subprocess.run([cli, "metrics", tmp, "--json"], capture_output=True, text=True, timeout=120)
            if p.returncode: fail(f"fivrs-cli metrics failed ({p.returncode}): {p.stderr[-300:]}"); return msg
            g = json.loads(p.stdout).get("gaze", {})
            segments = [f.get("segment") for f in g.get("fixations", [])]
            expected = ["Bone", "Facial nerve", "Bone", "Facial nerve", "Facial nerve", "Bone", None, None]
            if segments != expected: fail(f"fixation segments {segments}, expected {expected}")
            dwell = g.get("dwell_s", {})
            if set(dwell) != {"Bone", "Facial nerve"} or abs(dwell["Bone"] - 2.05) > 1 / 120 or abs(dwell["Facial nerve"] - 1.65) > 1 / 120:
                fail(f"dwell_s {dwell}, expected Bone 2.05, Facial nerve 1.65")
            if not isinstance(g.get("notes"), list): fail(f"gaze notes {g.get('notes')!r}")
            msg += f", metrics: {segments.count(None)} of {len(segments)} fixations on no segment, dwell {dwell}"
        return msg


ap = argparse.ArgumentParser()
ap.add_argument("--writer")
ap.add_argument("--killed")
ap.add_argument("--min-seconds", type=float, default=0.0)
ap.add_argument("--gaze-writer")
ap.add_argument("--vision-writer")
ap.add_argument("--cli")
a = ap.parse_args()
if a.gaze_writer: msg = check_gaze(a.gaze_writer, a.cli)
elif a.vision_writer: msg = check_vision_writer(a.vision_writer, a.cli)
else: msg = check_writer(a.writer) if a.writer else check_killed(a.killed, a.min_seconds)
if bad: print("; ".join(bad)[:3000]); sys.exit(1)
print("ok: " + msg)
