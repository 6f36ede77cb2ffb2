#!/usr/bin/env python3
"""Writes tests/user_models/*.gltf: small models as a user brings them from
a modelling program, with no light (and mostly no camera). test_user_models.cpp
renders each under the default light (scenes/default_light.cpp). Run from
anywhere:  python3 tests/user_models/make_user_models.py [DIR]
(DIR: write there instead; the ctest user_models_up_to_date compares.)
"""
import base64, json, math, os, struct, sys, zlib

HERE = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))


def data_uri(b, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(b).decode())


class Gltf:
    """One buffer that grows as accessors are added."""

    def __init__(self):
        self.buf = b""
        self.g = {"asset": {"version": "2.0", "generator": "make_user_models.py"}, "bufferViews": [],
                  "accessors": [], "meshes": [], "materials": [], "nodes": [], "scenes": [{"nodes": []}], "scene": 0}

    def accessor(self, fmt, values, kind, ctype, target, minmax=False):
        data = struct.pack("<%d%s" % (len(values), fmt), *values)
        while len(self.buf) % 4:
            self.buf += b"\0"
        self.g["bufferViews"].append({"buffer": 0, "byteOffset": len(self.buf), "byteLength": len(data),
                                      "target": target})
        self.buf += data
        n = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}[kind]
        a = {"bufferView": len(self.g["bufferViews"]) - 1, "componentType": ctype, "count": len(values) // n,
             "type": kind}
        if minmax:  # POSITION needs min and max (glTF 2.0 section 5.1.1)
            a["min"] = [min(values[i::3]) for i in range(3)]
            a["max"] = [max(values[i::3]) for i in range(3)]
        self.g["accessors"].append(a)
        return len(self.g["accessors"]) - 1

    def mesh(self, pos, nrm, uv, idx, material):
        attrs = {"POSITION": self.accessor("f", pos, "VEC3", 5126, 34962, True)}
        if nrm:
            attrs["NORMAL"] = self.accessor("f", nrm, "VEC3", 5126, 34962)
        if uv:
            attrs["TEXCOORD_0"] = self.accessor("f", uv, "VEC2", 5126, 34962)
        ind = self.accessor("I", idx, "SCALAR", 5125, 34963)
        self.g["meshes"].append({"primitives": [{"attributes": attrs, "indices": ind, "material": material}]})
        return len(self.g["meshes"]) - 1

    def material(self, m):
        self.g["materials"].append(m)
        return len(self.g["materials"]) - 1

    def node(self, n, root=True):
        self.g["nodes"].append(n)
        i = len(self.g["nodes"]) - 1
        if root:
            self.g["scenes"][0]["nodes"].append(i)
        return i

    def write(self, name):
        self.g["buffers"] = [{"byteLength": len(self.buf), "uri": data_uri(self.buf)}]
        with open(os.path.join(HERE, name), "w") as f:
            json.dump(self.g, f, indent=1)
            f.write("\n")


def diffuse(rgb, **extra):
    m = {"pbrMetallicRoughness": {"baseColorFactor": list(rgb) + [1], "metallicFactor": 0, "roughnessFactor": 1}}
    m.update(extra)
    return m


def cube(h=0.5):
    """24 vertices (flat faces), outward normals, CCW seen from outside."""
    pos, nrm, idx = [], [], []
    for axis in range(3):
        for sign in (1, -1):
            n = [0, 0, 0]
            n[axis] = sign
            u, v = [0, 0, 0], [0, 0, 0]
            u[(axis + 1) % 3] = 1
            v[(axis + 2) % 3] = 1
            if sign < 0:
                u, v = v, u
            base = len(pos) // 3
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                pos += [h * (n[i] + a * u[i] + b * v[i]) for i in range(3)]
                nrm += n
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, idx


def sphere(r=0.5, rings=16, segments=32):
    """A UV sphere with smooth normals and texture coordinates."""
    pos, nrm, uv, idx = [], [], [], []
    for i in range(rings + 1):
        th = math.pi * i / rings
        for j in range(segments + 1):
            ph = 2 * math.pi * j / segments
            n = [math.sin(th) * math.cos(ph), math.cos(th), -math.sin(th) * math.sin(ph)]
            pos += [r * c for c in n]
            nrm += n
            uv += [j / segments, i / rings]
    for i in range(rings):
        for j in range(segments):
            a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
            if i > 0:
                idx += [a, b, a + 1]
            if i < rings - 1:
                idx += [a + 1, b, b + 1]
    return pos, nrm, uv, idx


def plane(y=-0.5, s=2.0):
    pos = [-s, y, -s, -s, y, s, s, y, s, s, y, -s]
    return pos, [0, 1, 0] * 4, [0, 1, 2, 0, 2, 3]


def checker_png(n=8):
    """An n x n RGB checkerboard, red and white, as PNG bytes."""
    rows = b""
    for y in range(n):
        rows += b"\0" + b"".join(bytes((230, 40, 30) if (x + y) % 2 else (240, 240, 240)) for x in range(n))

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", n, n, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def main():
    # A diffuse cube of albedo 0.5 with no light and no camera.
    g = Gltf()
    p, n, i = cube()
    g.node({"mesh": g.mesh(p, n, None, i, g.material(diffuse((0.5, 0.5, 0.5))))})
    g.write("cube.gltf")

    # A sphere with a base-colour texture (a checkerboard) and smooth normals.
    g = Gltf()
    g.g["images"] = [{"uri": data_uri(checker_png(), "image/png")}]
    g.g["samplers"] = [{"magFilter": 9728, "minFilter": 9728}]
    g.g["textures"] = [{"source": 0, "sampler": 0}]
    m = diffuse((1, 1, 1))
    m["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    p, n, uv, i = sphere()
    g.node({"mesh": g.mesh(p, n, uv, i, g.material(m))})
    g.write("textured-sphere.gltf")

    # A glass sphere (KHR_materials_transmission + KHR_materials_ior) over a floor, with a camera.
    g = Gltf()
    g.g["extensionsUsed"] = ["KHR_materials_transmission", "KHR_materials_ior"]
    glass = diffuse((1, 1, 1), extensions={"KHR_materials_transmission": {"transmissionFactor": 1.0},
                                           "KHR_materials_ior": {"ior": 1.5}})
    glass["pbrMetallicRoughness"]["roughnessFactor"] = 0
    p, n, uv, i = sphere()
    g.node({"mesh": g.mesh(p, n, None, i, g.material(glass))})
    p, n, i = plane()
    g.node({"mesh": g.mesh(p, n, None, i, g.material(diffuse((0.7, 0.7, 0.7))))})
    g.g["cameras"] = [{"name": "front", "type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.01}},
                      {"name": "side", "type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.01}}]
    g.node({"camera": 0, "translation": [0, 0.6, 3.2], "rotation": [-0.0933, 0, 0, 0.9956]})
    g.node({"camera": 1, "translation": [3.0, 0.8, 0], "rotation": [-0.0863, 0.7018, 0.0863, 0.7018]})
    g.write("transmission.gltf")

    # A node hierarchy: a rotated, scaled parent carrying a table top and four legs.
    g = Gltf()
    p, n, i = cube()
    wood = g.mesh(p, n, None, i, g.material(diffuse((0.6, 0.4, 0.2))))
    legs = []
    for x, z in ((-0.8, -0.4), (0.8, -0.4), (-0.8, 0.4), (0.8, 0.4)):
        legs.append(g.node({"mesh": wood, "translation": [x, -0.5, z], "scale": [0.1, 1.0, 0.1]}, root=False))
    top = g.node({"mesh": wood, "scale": [2.0, 0.1, 1.0]}, root=False)
    g.node({"name": "table", "children": [top] + legs, "rotation": [0, 0.3827, 0, 0.9239], "scale": [0.8, 0.8, 0.8]})
    g.write("hierarchy.gltf")

    # Instancing: one mesh referenced by five nodes.
    g = Gltf()
    p, n, uv, i = sphere(0.3, 8, 16)
    ball = g.mesh(p, n, None, i, g.material(diffuse((0.2, 0.4, 0.8))))
    for k in range(5):
        g.node({"mesh": ball, "translation": [0.7 * (k - 2), 0.15 * k, 0]})
    g.write("instancing.gltf")
    print("wrote 5 models to", HERE)


main()
