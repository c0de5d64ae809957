#!/usr/bin/env python3
"""Rendered test sequences with exact masks, in the shared protocol's layout (frames/*.jpg, masks/*.png), for
checking the tracker on subjects this project has no real footage of: a person, and a horse swinging its legs.

    /usr/bin/python3 tools/bench/make_rendered_sequence.py SUBJECT OUT_DIR [--frames 50] [--blender blender]
        [--vertices]
    (or bench_tracking_davis.py / bench_tracking_open_parts.py --rendered SUBJECT, which render into
    /tmp/cmocap-bench/rendered/SUBJECT once and reuse it)
    SUBJECT: walk   -- the human rig walking as in the CMU recording 131_02 (its frames 700..994, 20 fps)
             dance  -- the human rig with every joint swinging within its limits (bench_solve_accuracy's
                       synthetic motion, period 24 frames), travelling 0.05 m per frame
             horse  -- the horse rig the same way (legs swinging 0.45 of their range, 0.05 m per frame)

The skinned rig is rendered by Blender (render_sequence_blender.py, Workbench, transparent film) and laid
over a real photograph: DAVIS horsejump-high's frame 0 with its horse and rider painted out (OpenCV's
inpainting), shifted as the following camera pans (a third of the subject's parallax: the background is
further away). The mask is the render's alpha; with --vertices, vertices.npy holds where each skin vertex
is in every frame (render_sequence_blender.py). Made here, so not the protocol's "real video nobody here
made": a check of generality beside it, not a replacement. Needs ../shared (the BVH and the background).
"""
import argparse
import pathlib
import shutil
import subprocess
import sys
import tempfile

import cv2
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
from bench_solve_accuracy import SHARED, bvh_motion, synthetic_motion  # noqa: E402


def swinging_motion(rig_name, frames):
    sys.path.insert(0, str(ROOT / "build" / "addon"))
    from contour_mocap import cmocap
    rig = cmocap.Rig.load(str(ROOT / "rigs" / f"{rig_name}.json"))
    rotations, translation = synthetic_motion(rig, frames, "walk", seed=3)
    if rig_name == "human":  # stand on the ground: the rig's root translation is the hips' height
        translation[:, 2] += 0.95
    return rotations, translation


def background(size):
    """DAVIS horsejump-high frame 0 without its horse and rider, 1.3x larger than the frame (room to pan)."""
    seq = SHARED / "data" / "davis" / "horsejump-high"
    image = cv2.imread(str(seq / "frames" / "00000.jpg"))
    mask = cv2.dilate((cv2.imread(str(seq / "masks" / "00000.png"), 0) > 0).astype(np.uint8), np.ones((15, 15), np.uint8))
    clean = cv2.inpaint(image, mask * 255, 9, cv2.INPAINT_TELEA)
    w, h = int(size[0] * 1.3), int(size[1] * 1.3)
    return cv2.resize(clean, (w, h), interpolation=cv2.INTER_CUBIC)


def composite(render_dir, out, size):
    px_per_m, travel = (render_dir / "camera.txt").read_text().split("\n")[:2]
    travel = np.array([float(v) for v in travel.split()])
    back = background(size)
    (out / "frames").mkdir(parents=True, exist_ok=True)
    (out / "masks").mkdir(parents=True, exist_ok=True)
    margin = (back.shape[1] - size[0]) // 2
    for k, t in enumerate(travel):
        rgba = cv2.imread(str(render_dir / f"{k:05d}.png"), cv2.IMREAD_UNCHANGED)
        # The camera moves -Y with the subject; the image's +x is world +Y, so the scene slides to the right.
        shift = int(round(np.clip(-t * float(px_per_m) / 3.0, -margin, margin)))
        x0, y0 = margin - shift, (back.shape[0] - size[1]) // 2
        frame = back[y0:y0 + size[1], x0:x0 + size[0]].astype(np.float32)
        alpha = rgba[:, :, 3:].astype(np.float32) / 255.0
        frame = rgba[:, :, :3] * alpha + frame * (1.0 - alpha)
        cv2.imwrite(str(out / "frames" / f"{k:05d}.jpg"), frame.astype(np.uint8), [cv2.IMWRITE_JPEG_QUALITY, 95])
        cv2.imwrite(str(out / "masks" / f"{k:05d}.png"), ((rgba[:, :, 3] > 127) * 255).astype(np.uint8))


SUBJECTS = ("walk", "dance", "horse")
CACHE = pathlib.Path("/tmp/cmocap-bench/rendered")


def make_sequence(subject, out, frames=50, size=(854, 480), blender="blender", vertices=False):
    """Renders SUBJECT into out/frames and out/masks (about a minute); with `vertices` also out/vertices.npy."""
    if subject == "walk":
        rotations, translation = bvh_motion(frames, step=6, first=700)
    else:
        rotations, translation = swinging_motion("human" if subject == "dance" else "horse", frames)
    rig = "horse" if subject == "horse" else "human"
    with tempfile.TemporaryDirectory() as tmp:
        motion = pathlib.Path(tmp) / "motion.npz"
        np.savez(motion, rotations=rotations, translation=translation)
        done = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                               str(HERE / "render_sequence_blender.py"), "--", str(pathlib.Path(tmp) / "render"),
                               "--motion", str(motion), "--rig", rig, "--size", f"{size[0]}x{size[1]}"] +
                              (["--vertices"] if vertices else []),
                              capture_output=True, text=True)
        if done.returncode != 0:  # Blender's output only when it failed (it prints GPU notices on success too)
            sys.exit(f"rendering {subject} failed:\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
        composite(pathlib.Path(tmp) / "render", pathlib.Path(out), size)
        if vertices:  # the subject is not shifted in the composite: the same pixels
            shutil.copy(pathlib.Path(tmp) / "render" / "vertices.npy", pathlib.Path(out) / "vertices.npy")


def rendered_sequence(subject):
    """The default-size sequence of SUBJECT in CACHE with its vertices.npy, rendered first if it is not there
    (for the benches' --rendered option)."""
    out = CACHE / subject
    if len(list((out / "masks").glob("*.png"))) < 50 or not (out / "vertices.npy").exists():
        print(f"rendering {subject} into {out} (about a minute) ...", flush=True)
        make_sequence(subject, out, vertices=True)
    return str(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("subject", choices=SUBJECTS)
    ap.add_argument("out")
    ap.add_argument("--frames", type=int, default=50)
    ap.add_argument("--size", default="854x480")
    ap.add_argument("--blender", default="blender")
    ap.add_argument("--vertices", action="store_true", help="also write vertices.npy (each skin vertex's pixels)")
    args = ap.parse_args()
    make_sequence(args.subject, args.out, args.frames, tuple(int(v) for v in args.size.split("x")), args.blender,
                  args.vertices)
    print(f"wrote {args.frames} frames and masks to {args.out}")


if __name__ == "__main__":
    main()
