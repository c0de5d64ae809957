"""Blender side of make_rendered_sequence.py: a skinned bundled rig moving as given, seen from the side by
a camera that follows it at half its speed, rendered by Workbench on a transparent film (RGBA PNGs: the
alpha is the ground-truth mask).

    blender -b --factory-startup --python-exit-code 1 --python tools/bench/render_sequence_blender.py -- \
        OUT_DIR --motion MOTION.npz --rig human|horse [--size 854x480] [--vertices]

The human wears vertex-colour clothes by body part (the dominant bone of each vertex), the horse a bay coat
with dark lower legs; both with a fine random mottle, so that there is texture for tracking, like cloth or
hair. OUT_DIR/camera.txt gets the camera's travel along Y per frame (m) and the image's px per metre at the
subject, for the background's parallax; with --vertices, OUT_DIR/vertices.npy every skin vertex's image
position per frame ((F, V, 2) float32 pixels, x right, y down, (0, 0) the centre of the top-left pixel):
where each bit of the surface went, for measuring how far tracked points slide along the outline.
"""

import argparse
import pathlib
import sys

import bpy
import numpy as np
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "addon"))

from contour_mocap.blender import armature_build, rig_operators, skin_build  # noqa: E402
from contour_mocap.core import rig_file  # noqa: E402

# Body part of each bone -> linear RGB colour (skin, a striped shirt, jeans, dark shoes).
SKIN, SHIRT, JEANS, SHOES = (0.62, 0.42, 0.32), (0.55, 0.08, 0.06), (0.06, 0.10, 0.25), (0.03, 0.03, 0.03)
HORSE_COAT, HORSE_DARK = (0.30, 0.12, 0.05), (0.04, 0.03, 0.03)
HORSE_DARK_PARTS = ("fore_proximal_phalanx", "fore_middle_phalanx", "fore_distal_phalanx", "hind_proximal_phalanx",
                    "hind_middle_phalanx", "hind_distal_phalanx", "carpus", "tarsus", "metacarpus", "metatarsus")
PARTS = {
    SKIN: ("lowerneck", "Neck", "Head", "lhand", "LFingers", "LThumb", "rhand", "RFingers", "RThumb",
           "LeftWrist", "RightWrist"),
    SHIRT: ("lowerback", "Chest", "Chest2", "LeftCollar", "LeftShoulder", "LeftElbow", "RightCollar",
            "RightShoulder", "RightElbow"),
    JEANS: ("Hips", "LHipJoint", "LeftHip", "LeftKnee", "RHipJoint", "RightHip", "RightKnee"),
    SHOES: ("LeftAnkle", "LeftToe", "RightAnkle", "RightToe"),
}


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("out")
    p.add_argument("--motion", required=True, help=".npz with rotations (F, S, 4) and translation (F, 3)")
    p.add_argument("--rig", choices=["human", "horse"], required=True)
    p.add_argument("--size", default="854x480")
    p.add_argument("--vertices", action="store_true", help="also write vertices.npy (about 20 s and 20 MB more)")
    return p.parse_args(argv)


def part_colour(rig_name, bone):
    if rig_name == "horse":
        return HORSE_DARK if bone.split(".")[0] in HORSE_DARK_PARTS else HORSE_COAT
    return next((colour for colour, names in PARTS.items() if bone in names), SKIN)


def paint(skin, rig_name, rng):
    """A colour attribute from each vertex's dominant bone, mottled by ±25 % per vertex, the shirt striped."""
    mesh = skin.data
    names = [g.name for g in skin.vertex_groups]
    colours = np.empty((len(mesh.vertices), 4))
    for v in mesh.vertices:
        dominant = max(v.groups, key=lambda g: g.weight, default=None)
        part = part_colour(rig_name, names[dominant.group]) if dominant else SKIN
        if part == SHIRT and int(v.co.z * 25.0) % 2 == 0:
            part = (0.8, 0.75, 0.7)  # white stripes 4 cm wide, 8 cm apart
        colours[v.index, :3] = np.array(part) * rng.uniform(0.75, 1.25)
        colours[v.index, 3] = 1.0
    attribute = mesh.color_attributes.new("clothes", "FLOAT_COLOR", "POINT")
    attribute.data.foreach_set("color", colours.ravel())
    mesh.color_attributes.active_color = attribute


def vertex_pixels(scene, camera, skin, size):
    """The deformed skin's vertices in image pixels, (V, 2)."""
    evaluated = skin.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    out = np.empty((len(mesh.vertices), 2), np.float32)
    for v in mesh.vertices:
        u, w, _ = world_to_camera_view(scene, camera, evaluated.matrix_world @ v.co)
        out[v.index] = (u * size[0] - 0.5, (1.0 - w) * size[1] - 0.5)
    evaluated.to_mesh_clear()
    return out


def setup_scene(size):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.display_settings.display_device = "sRGB"
    scene.view_settings.view_transform = "Standard"
    shading = scene.display.shading
    shading.light = "STUDIO"
    shading.color_type = "VERTEX"
    shading.show_cavity = True
    scene.world = bpy.data.worlds.new("world")
    return scene


def main():
    args = parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    scene = setup_scene(size)
    rig = rig_file.load_rig(ROOT / "rigs" / f"{args.rig}.json")
    arm = armature_build.build_armature(rig)
    bind = rig_operators.bind_pose(rig) if args.rig == "human" else None
    skin = skin_build.build_skin(arm, rig, bind_pose=bind)
    arm.hide_render = True
    paint(skin, args.rig, np.random.default_rng(0))
    motion = np.load(args.motion)
    rotations, translation = motion["rotations"], motion["translation"]
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    camera.data.lens = 50.0
    # The subject's size at frame 0 (its bones) sets the distance: its height 60 % of the frame's.
    armature_build.apply_pose(arm, rig, rotations[0], translation[0])
    bpy.context.view_layer.update()
    joints = np.array([arm.matrix_world @ p for b in arm.pose.bones for p in (b.head, b.tail)])
    centre, height = (joints.min(0) + joints.max(0)) / 2, 1.15 * np.ptp(joints[:, 2])  # 1.15: the flesh
    frame_height_per_m = 2.0 * np.tan(np.arctan(18.0 / camera.data.lens) * size[1] / size[0])
    distance = height / (0.6 * frame_height_per_m)
    travel, vertices = [], []
    for k in range(len(rotations)):
        armature_build.apply_pose(arm, rig, rotations[k], translation[k])
        # The walk goes along world Y; the camera, on +X looking back, follows at half the subject's speed.
        travel.append(0.5 * (translation[k, 1] - translation[0, 1]))
        target = Vector((centre[0], centre[1] + travel[-1], centre[2]))
        camera.location = target + Vector((distance, 0.0, 0.05 * distance))
        camera.rotation_euler = (target - camera.location).to_track_quat("-Z", "Y").to_euler()
        bpy.context.view_layer.update()
        scene.render.filepath = str(out / f"{k:05d}.png")
        bpy.ops.render.render(write_still=True)
        if args.vertices:
            vertices.append(vertex_pixels(scene, camera, skin, size))
    if args.vertices:
        np.save(out / "vertices.npy", np.array(vertices))
    px_per_m = size[1] / (frame_height_per_m * distance)
    (out / "camera.txt").write_text(f"{px_per_m:.4f}\n" + " ".join(f"{t:.5f}" for t in travel) + "\n")


if __name__ == "__main__":
    main()
