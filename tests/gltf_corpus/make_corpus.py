#!/usr/bin/env python3
"""Writes the malformed glTF corpus (tests/gltf_corpus/*.gltf|glb|bin) and
expected.txt, one line per file: FILE<TAB>error|warning<TAB>expected text.
test_gltf_corpus.cpp loads each file through pl::scenes::loadScene and checks
that it fails with one line naming the file and containing the text (error),
or loads with a warning containing it (warning). Run from anywhere:
    python3 tests/gltf_corpus/make_corpus.py
"""
import base64, copy, json, math, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))
expected = []


def data_uri(b):
    return "data:application/octet-stream;base64," + base64.b64encode(b).decode()


def f32(*v):
    return struct.pack("<%df" % len(v), *v)


def u32(*v):
    return struct.pack("<%dI" % len(v), *v)


def base(positions=(0, 0, 0, 1, 0, 0, 0, 1, 0), indices=(0, 1, 2), emissive=True, camera=True):
    """A valid one-triangle scene (emissive, so it has a light) seen by a camera."""
    pos, idx = f32(*positions), u32(*indices)
    buf = pos + idx
    g = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(buf), "uri": data_uri(buf)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions) // 3, "type": "VEC3"},
                      {"bufferView": 1, "componentType": 5125, "count": len(indices), "type": "SCALAR"}],
        "materials": [{"emissiveFactor": [1, 1, 1] if emissive else [0, 0, 0],
                       "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1], "metallicFactor": 0}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    if camera:
        g["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.01}}]
        g["nodes"].append({"camera": 0, "translation": [0.3, 0.3, 3]})
        g["scenes"][0]["nodes"].append(1)
    return g


def write(name, g, kind, text):
    path = os.path.join(HERE, name)
    if isinstance(g, (bytes, str)):
        mode = "wb" if isinstance(g, bytes) else "w"
        with open(path, mode) as f:
            f.write(g)
    else:
        with open(path, "w") as f:
            json.dump(g, f, indent=1)
    expected.append((name, kind, text))


# --- broken files ---
write("broken-json.gltf", '{"asset": {"version": "2.0"}, "scenes": [', "error", "invalid JSON: parse error at line 1")
write("not-json.gltf", "this is not a glTF file\n", "error", "invalid JSON")
write("empty.gltf", "", "error", "the file is empty")
write("json-array.gltf", "[1, 2, 3]", "error", "not a JSON object")
write("no-asset-version.gltf", {"scenes": [{"nodes": []}]}, "error", "version")

# --- buffers ---
g = base()
g["buffers"][0] = {"byteLength": 48, "uri": "missing-buffer.bin"}
write("missing-buffer.gltf", g, "error", "missing-buffer.bin")
g = base()
g["buffers"][0] = {"byteLength": 4000, "uri": "truncated-buffer.bin"}
with open(os.path.join(HERE, "truncated-buffer.bin"), "wb") as f:
    f.write(f32(0, 0, 0, 1, 0, 0, 0, 1, 0) + u32(0, 1, 2))
write("truncated-buffer.gltf", g, "error", "requestedBytes 4000, but got 48")
g = base()
g["bufferViews"][1]["byteLength"] = 400
write("bufferview-past-buffer.gltf", g, "error", "runs past the end of buffer 0")
g = base()
g["accessors"][0]["count"] = 1000
write("accessor-past-view.gltf", g, "error", "do not fit in bufferView 0")
g = base()
g["accessors"][0]["byteOffset"] = 2**62
write("accessor-huge-offset.gltf", g, "error", "do not fit in bufferView 0")
g = base()
g["bufferViews"][0]["byteStride"] = 8
write("stride-too-small.gltf", g, "error", "byteStride")

# --- indices ---
write("index-out-of-range.gltf", base(indices=(0, 1, 7)), "error", "index 7 (at 2) is out of range (3 vertices)")
g = base()
g["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99
write("accessor-missing.gltf", g, "error", "accessor 99")
g = base()
g["scenes"][0]["nodes"] = [0, 7]
write("node-missing.gltf", g, "error", "node 7")
g = base()
g["nodes"][0]["children"] = [2]
g["nodes"].append({"children": [0]})
write("node-cycle.gltf", g, "error", "is its own ancestor")
g = base()
g["meshes"][0]["primitives"][0]["material"] = 5
write("material-missing.gltf", g, "error", "material 5")

# --- primitives ---
g = base()
g["meshes"][0]["primitives"][0]["mode"] = 9
write("bad-mode.gltf", g, "error", "invalid primitive mode 9")
g = base()
g["accessors"][0]["type"] = "VEC2"
write("position-not-vec3.gltf", g, "error", "must be VEC3")
g = base()
g["accessors"][0]["componentType"] = 5125
write("position-uint.gltf", g, "error", "unsupported componentType")
g = base()
g["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 1, "componentType": 5125},
                               "values": {"bufferView": 0}}
write("sparse.gltf", g, "error", "sparse accessors are not supported")
write("nan-position.gltf", base(positions=(0, 0, 0, float("nan"), 0, 0, 0, 1, 0)), "error", "non-finite value")
write("inf-position.gltf", base(positions=(0, 0, 0, float("inf"), 0, 0, 0, 1, 0)), "error", "non-finite value")
g = base()
g["meshes"][0]["primitives"].append({"attributes": {"POSITION": 0}, "mode": 1})
write("lines.gltf", g, "warning", "is points or lines, not triangles; skipped")
write("zero-area.gltf", base(positions=(0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0), indices=(0, 1, 2, 0, 1, 3, 1, 1, 2)),
      "warning", "2 zero-area triangles dropped")

# --- scene content ---
write("no-light.gltf", base(emissive=False), "warning", "the scene has no light: rendering under the default light")
write("no-camera.gltf", base(camera=False), "warning", "no camera in the scene")
g = base()
g["cameras"][0]["perspective"]["yfov"] = 0
write("camera-zero-fov.gltf", g, "error", "yfov must be in (0, pi)")
g = base()
g["cameras"][0]["type"] = "orthographic"
g["cameras"][0]["orthographic"] = {"xmag": 1, "ymag": 1, "znear": 0.01, "zfar": 10}
write("orthographic-camera.gltf", g, "warning", "only perspective cameras")
g = base()
g["nodes"][0]["rotation"] = [0, 0, 0, 0]
write("zero-quaternion.gltf", g, "error", "rotation is a zero quaternion")
g = base()
g["nodes"][0]["translation"] = [0, 1]
write("bad-translation.gltf", g, "error", "translation must have 3 numbers")
g = base()
g["extensionsRequired"] = ["KHR_draco_mesh_compression"]
g["extensionsUsed"] = ["KHR_draco_mesh_compression"]
write("required-extension.gltf", g, "error", "requires the extension KHR_draco_mesh_compression")
g = base()
g["nodes"][0]["extras"] = {"pathlab": {"sphere": {"radius": "big"}}}
write("bad-sphere-extras.gltf", g, "error", "extras.pathlab.radius must be a finite number")
g = base()
g["materials"][0]["emissiveFactor"] = [1, -1, 1]
write("negative-emission.gltf", g, "error", "emissiveFactor")
g = base()
g["extensionsUsed"] = ["KHR_lights_punctual"]
g["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 10}]}}
g["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 3}}})
g["scenes"][0]["nodes"].append(2)
write("light-missing.gltf", g, "error", "light 3 does not exist")
# A closed cube with its fronts outside, the camera in it, a point light in it.
cube = [x for i in range(8) for x in ((i & 1) * 2 - 1, (i >> 1 & 1) * 2 - 1, (i >> 2 & 1) * 2 - 1)]
faces = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
idx = [i for a, b, c, d in faces for i in (a, b, c, c, d, a)]
g = base(positions=cube, indices=idx, emissive=False)
g["nodes"][1]["translation"] = [0, 0, 0]
g["extensionsUsed"] = ["KHR_lights_punctual"]
g["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 100}]}}
g["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 0}}, "translation": [0.2, 0.2, 0.2]})
g["scenes"][0]["nodes"].append(2)
write("camera-inside.gltf", g, "warning", "is inside geometry")

# --- binary ---
js = json.dumps(base()).encode()
js += b" " * (-len(js) % 4)
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js)) + struct.pack("<I4s", len(js), b"JSON") + js
write("truncated.glb", glb[: len(glb) // 2], "error", "Invalid glTF binary")
write("bad-glb-version.glb", struct.pack("<4sII", b"glTF", 7, 12) + b"", "error", "Too short data size for glTF Binary")

with open(os.path.join(HERE, "expected.txt"), "w") as f:
    f.write("# FILE<TAB>error|warning<TAB>text the message must contain (make_corpus.py writes this file)\n")
    for name, kind, text in expected:
        f.write("%s\t%s\t%s\n" % (name, kind, text))
print("%d corpus files" % len(expected))
