#!/usr/bin/env python3
"""Writes the hand-made Collada 1.4.1 test assets next to this script:

  skinned_bar.dae   a square bar 0.2 x 3 x 0.2 along +Y, skinned to three joints one unit apart,
                    with two clips whose first key is the bind pose;
  skeleton_bar.dae  the same skeleton and clips without the bar (an animation-only export).

Both are in metres (<unit meter="1"/>); tests/io/unit_scale_test.cpp rewrites the unit. Run it
from anywhere: python3 tests/assets/make_collada_bars.py. No assimp-testmodels Collada file is
skinned, animated and readable by Assimp 5.2.5, hence these."""

import math
import os

RINGS = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]  # heights of the bar's vertex rings
HALF = 0.1  # half the bar's width
JOINTS = ["Bone0", "Bone1", "Bone2"]
JOINT_Y = [0.0, 1.0, 2.0]  # heights of the joints at bind time
ARMATURE = (0.5, 0.0, 0.0)  # translation of the non-joint node above the skeleton root
TIMES = [0.0, 0.5, 1.0]  # key times of every channel, seconds


# ---- 4x4 matrices as row-major lists of rows (Collada's order) ----

def translate(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def scale(sx, sy, sz):
    return [[sx, 0, 0, 0], [0, sy, 0, 0], [0, 0, sz, 0], [0, 0, 0, 1]]


def rot(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "x":
        return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]
    if axis == "y":
        return [[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]]
    return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def rigid_inverse(m):
    rt = [[m[c][r] for c in range(3)] for r in range(3)]
    t = [-sum(rt[i][k] * m[k][3] for k in range(3)) for i in range(3)]
    return [rt[0] + [t[0]], rt[1] + [t[1]], rt[2] + [t[2]], [0, 0, 0, 1]]


def apply(m, p):
    return tuple(sum(m[i][k] * p[k] for k in range(3)) + m[i][3] for i in range(3))


def num(v):
    text = "%.9g" % v
    return "0" if text == "-0" else text


def nums(values):
    return " ".join(num(v) for v in values)


def mat(m):
    return nums(x for row in m for x in row)


# ---- the rig ----

LOCAL = [translate(0, 0, 0), translate(0, 1, 0), translate(0, 1, 0)]  # joints' rest = bind locals
INVERSE_BIND = [translate(-ARMATURE[0], -y, 0) for y in JOINT_Y]

# The node holding the skin sits under the Armature with a transform of its own. Its vertices are
# in its local frame and the bind shape matrix is its world transform at bind time, as exporters
# write it, so the skin at the bind pose puts the bar where the node does.
BAR_LOCAL = mul(translate(0.0, 0.0, 0.25), rot("y", 30))
BAR_WORLD = mul(translate(*ARMATURE), BAR_LOCAL)

CLIPS = [
    ("bend", {
        "Bone1": [LOCAL[1], mul(LOCAL[1], rot("z", 30)), mul(LOCAL[1], rot("z", 60))],
        "Bone2": [LOCAL[2], mul(LOCAL[2], rot("x", 45)), mul(LOCAL[2], mul(rot("x", 20), scale(1.5, 1, 1.5)))],
    }),
    ("twist", {
        "Bone0": [LOCAL[0], mul(translate(0, 0.25, 0), rot("y", 90)), mul(translate(0.3, 0, 0), rot("y", 170))],
        "Bone2": [LOCAL[2], mul(LOCAL[2], rot("z", -40)), mul(LOCAL[2], rot("z", -80))],
    }),
]


def bar_geometry():
    world = [(x + ARMATURE[0], y, z) for y in RINGS for (x, z) in [(-HALF, -HALF), (HALF, -HALF), (HALF, HALF), (-HALF, HALF)]]
    to_bar = rigid_inverse(BAR_WORLD)
    local = [apply(to_bar, p) for p in world]
    quads = []
    for r in range(len(RINGS) - 1):
        a, b = 4 * r, 4 * (r + 1)
        quads += [(a + k, a + (k + 1) % 4, b + (k + 1) % 4, b + k) for k in range(4)]
    top = 4 * (len(RINGS) - 1)
    quads += [(3, 2, 1, 0), (top, top + 1, top + 2, top + 3)]
    return world, local, quads


def weights_for(y):
    """The two joints nearest in height, blended linearly; above the last joint, the last alone."""
    if y >= JOINT_Y[-1]:
        return [(len(JOINTS) - 1, 1.0)]
    j = int(y)
    f = y - JOINT_Y[j]
    return [(j, 1.0 - f)] + ([(j + 1, f)] if f > 0 else [])


def source(out, ident, values, stride, params, names=False, pad="      "):
    array = "Name_array" if names else "float_array"
    count = len(values)
    text = " ".join(values) if names else nums(values)
    out.append('%s<source id="%s">' % (pad, ident))
    out.append('%s  <%s id="%s-array" count="%d">%s</%s>' % (pad, array, ident, count, text, array))
    out.append('%s  <technique_common>' % pad)
    out.append('%s    <accessor source="#%s-array" count="%d" stride="%d">%s</accessor>' % (
        pad, ident, count // stride, stride, "".join('<param name="%s" type="%s"/>' % p for p in params)))
    out.append('%s  </technique_common>' % pad)
    out.append('%s</source>' % pad)


def geometry_and_skin(out):
    world, local, quads = bar_geometry()
    out.append('  <library_geometries>')
    out.append('    <geometry id="bar-mesh" name="bar">')
    out.append('      <mesh>')
    source(out, "bar-positions", [c for p in local for c in p], 3,
           [("X", "float"), ("Y", "float"), ("Z", "float")], pad="        ")
    out.append('        <vertices id="bar-vertices"><input semantic="POSITION" source="#bar-positions"/></vertices>')
    out.append('        <polylist count="%d">' % len(quads))
    out.append('          <input semantic="VERTEX" source="#bar-vertices" offset="0"/>')
    out.append('          <vcount>%s</vcount>' % " ".join("4" for _ in quads))
    out.append('          <p>%s</p>' % " ".join(str(i) for q in quads for i in q))
    out.append('        </polylist>')
    out.append('      </mesh>')
    out.append('    </geometry>')
    out.append('  </library_geometries>')

    weights, vcount, pairs = [], [], []
    for (_, y, _) in world:
        influences = weights_for(y)
        vcount.append(len(influences))
        for (joint, weight) in influences:
            pairs += [joint, len(weights)]
            weights.append(weight)
    out.append('  <library_controllers>')
    out.append('    <controller id="bar-skin" name="bar-skin">')
    out.append('      <skin source="#bar-mesh">')
    out.append('        <bind_shape_matrix>%s</bind_shape_matrix>' % mat(BAR_WORLD))
    source(out, "bar-skin-joints", JOINTS, 1, [("JOINT", "name")], names=True, pad="        ")
    source(out, "bar-skin-bind-poses", [x for m in INVERSE_BIND for row in m for x in row], 16,
           [("TRANSFORM", "float4x4")], pad="        ")
    source(out, "bar-skin-weights", weights, 1, [("WEIGHT", "float")], pad="        ")
    out.append('        <joints>')
    out.append('          <input semantic="JOINT" source="#bar-skin-joints"/>')
    out.append('          <input semantic="INV_BIND_MATRIX" source="#bar-skin-bind-poses"/>')
    out.append('        </joints>')
    out.append('        <vertex_weights count="%d">' % len(world))
    out.append('          <input semantic="JOINT" source="#bar-skin-joints" offset="0"/>')
    out.append('          <input semantic="WEIGHT" source="#bar-skin-weights" offset="1"/>')
    out.append('          <vcount>%s</vcount>' % " ".join(str(c) for c in vcount))
    out.append('          <v>%s</v>' % " ".join(str(i) for i in pairs))
    out.append('        </vertex_weights>')
    out.append('      </skin>')
    out.append('    </controller>')
    out.append('  </library_controllers>')


def animations(out):
    # One <animation> per clip holding all its channels: Assimp 5.2.5 makes one aiAnimation of
    # each (it does not read <library_animation_clips>).
    out.append('  <library_animations>')
    for clip, channels in CLIPS:
        out.append('    <animation id="%s" name="%s">' % (clip, clip))
        for joint, keys in channels.items():
            ident = "%s-%s" % (clip, joint)
            source(out, ident + "-input", TIMES, 1, [("TIME", "float")])
            source(out, ident + "-output", [x for m in keys for row in m for x in row], 16, [("TRANSFORM", "float4x4")])
            source(out, ident + "-interpolation", ["LINEAR"] * len(TIMES), 1, [("INTERPOLATION", "name")], names=True)
            out.append('      <sampler id="%s-sampler">' % ident)
            for semantic, suffix in (("INPUT", "input"), ("OUTPUT", "output"), ("INTERPOLATION", "interpolation")):
                out.append('        <input semantic="%s" source="#%s-%s"/>' % (semantic, ident, suffix))
            out.append('      </sampler>')
        for joint in channels:
            out.append('      <channel source="#%s-%s-sampler" target="%s/transform"/>' % (clip, joint, joint))
        out.append('    </animation>')
    out.append('  </library_animations>')


def visual_scene(out, with_bar):
    out.append('  <library_visual_scenes>')
    out.append('    <visual_scene id="Scene" name="Scene">')
    out.append('      <node id="Armature" name="Armature" type="NODE">')
    out.append('        <translate sid="location">%s</translate>' % nums(ARMATURE))
    pad = "        "
    for j, name in enumerate(JOINTS):
        out.append('%s<node id="%s" name="%s" sid="%s" type="JOINT">' % (pad, name, name, name))
        out.append('%s  <matrix sid="transform">%s</matrix>' % (pad, mat(LOCAL[j])))
        pad += "  "
    for _ in JOINTS:
        pad = pad[:-2]
        out.append('%s</node>' % pad)
    if with_bar:
        out.append('        <node id="bar" name="bar" type="NODE">')
        out.append('          <matrix sid="transform">%s</matrix>' % mat(BAR_LOCAL))
        out.append('          <instance_controller url="#bar-skin"><skeleton>#Bone0</skeleton></instance_controller>')
        out.append('        </node>')
    out.append('      </node>')
    out.append('    </visual_scene>')
    out.append('  </library_visual_scenes>')


def document(with_bar):
    what = ("a square bar 0.2 x 3 x 0.2 along +Y under a node \"bar\" with its own transform, skinned "
            "to three joints one metre apart") if with_bar else "three joints one metre apart, no mesh"
    out = ['<?xml version="1.0" encoding="utf-8"?>',
           '<!-- rigscope test asset written by tests/assets/make_collada_bars.py: %s, below a non-joint' % what,
           '     node "Armature" that moves everything 0.5 m along X. Clips "bend" and "twist" key full joint',
           '     matrices at 0, 0.5 and 1 s; the key at 0 s is every joint\'s rest transform, its bind pose. -->',
           '<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">',
           '  <asset>',
           '    <contributor><authoring_tool>rigscope make_collada_bars.py</authoring_tool></contributor>',
           '    <created>2024-01-01T00:00:00</created>',
           '    <modified>2024-01-01T00:00:00</modified>',
           '    <unit name="meter" meter="1"/>',
           '    <up_axis>Y_UP</up_axis>',
           '  </asset>']
    if with_bar:
        geometry_and_skin(out)
    animations(out)
    visual_scene(out, with_bar)
    out += ['  <scene>', '    <instance_visual_scene url="#Scene"/>', '  </scene>', '</COLLADA>']
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    for name, with_bar in (("skinned_bar.dae", True), ("skeleton_bar.dae", False)):
        with open(os.path.join(here, name), "w") as f:
            f.write(document(with_bar))
