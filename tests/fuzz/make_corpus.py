#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora (nothing is fetched): OUTPUT_DIR/{obj,ply,
off,polygons,ops}/. Deterministic: the same files on every run.

Seeds are the shapes pamesh works on (capsules, tori, octahedra: PAMs and
near-PAMs) written in each format's variants (comments, v/vt/vn corners,
negative indices, continuation lines, quads, ASCII and both binary PLY byte
orders, extra properties and elements, OFF colours), plus the bad-input
corpus (tests/bad_input), the polygon arrays of the same shapes in
fuzz_polygons' encoding, and random operation sequences for fuzz_ops.

Usage: make_corpus.py OUTPUT_DIR
"""
import math
import random
import struct
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def orient(positions, faces, centre_of):
    """Turns every face so its normal points away from centre_of(face centroid)."""
    out = []
    for f in faces:
        p = [positions[i] for i in f]
        c = [sum(q[k] for q in p) / len(p) for k in range(3)]
        a = [p[1][k] - p[0][k] for k in range(3)]
        b = [p[2][k] - p[0][k] for k in range(3)]
        n = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        o = centre_of(c)
        d = sum(n[k] * (c[k] - o[k]) for k in range(3))
        out.append(list(f) if d > 0 else list(reversed(f)))
    return out


def capsule(loops, spines, radius=2.0, length=6.0):
    """A capsule along z (Figure 4b): two polar fans and loops-1 rings."""
    pos = [(0.0, 0.0, -length / 2)]
    for i in range(loops):
        z = -length / 2 + (i + 1) * length / (loops + 1)
        for j in range(spines):
            t = 2 * math.pi * j / spines
            pos.append((radius * math.cos(t), radius * math.sin(t), z))
    pos.append((0.0, 0.0, length / 2))
    top = len(pos) - 1

    def v(i, j):
        return 1 + i * spines + j % spines

    faces = [(0, v(0, j), v(0, j + 1)) for j in range(spines)]
    for i in range(loops - 1):
        faces += [(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)) for j in range(spines)]
    faces += [(top, v(loops - 1, j), v(loops - 1, j + 1)) for j in range(spines)]
    return pos, orient(pos, faces, lambda c: (0.0, 0.0, c[2]))


def torus(major, minor, big=4.0, small=1.5):
    pos = []
    for i in range(major):
        a = 2 * math.pi * i / major
        for j in range(minor):
            b = 2 * math.pi * j / minor
            r = big + small * math.cos(b)
            pos.append((r * math.cos(a), r * math.sin(a), small * math.sin(b)))

    def v(i, j):
        return (i % major) * minor + j % minor

    faces = [(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)) for i in range(major) for j in range(minor)]

    def core(c):
        r = math.hypot(c[0], c[1])
        return (big * c[0] / r, big * c[1] / r, 0.0)

    return pos, orient(pos, faces, core)


def octahedron(s=2.0):
    pos = [(s, 0, 0), (-s, 0, 0), (0, s, 0), (0, -s, 0), (0, 0, s), (0, 0, -s)]
    faces = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    return pos, orient(pos, faces, lambda c: (0.0, 0.0, 0.0))


SHAPES = {
    "capsule_1x3": capsule(1, 3),
    "capsule_2x4": capsule(2, 4),
    "capsule_4x8": capsule(4, 8),
    "torus_6x4": torus(6, 4),
    "octahedron": octahedron(),
}


def num(x):
    return repr(float(x)) if x != int(x) else str(int(x))


# ---- OBJ ---------------------------------------------------------------------

def obj_variants(pos, faces):
    plain = "".join(f"v {num(p[0])} {num(p[1])} {num(p[2])}\n" for p in pos)
    plain += "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces)
    yield "plain", plain
    rich = "# comment\no shape\nmtllib none.mtl\n"
    rich += "".join(f"v {p[0]:+.6e} {p[1]} {p[2]} 1.0\nvt 0.5 0.5\nvn 0 0 1\n" for p in pos)
    rich += "g part\ns 1\nusemtl m\n"
    rich += "".join("f " + " ".join(f"{i + 1}/{i + 1}/{i + 1}" for i in f) + "\n" for f in faces)
    yield "rich", rich
    neg = ""
    for p in pos:
        neg += f"v {num(p[0])} {num(p[1])} {num(p[2])}\n"
    n = len(pos)
    neg += "".join("f " + " ".join(f"{i - n}//1" for i in f) + "  # tail\n" for f in faces)
    yield "negative", neg
    cont = plain.replace("\nf ", "\nf \\\n ", 3)
    yield "continued", cont


# ---- PLY ---------------------------------------------------------------------

def ply_ascii(pos, faces, extra=False):
    h = ["ply", "format ascii 1.0", "comment seed", f"element vertex {len(pos)}"]
    h += ["property double x", "property double y", "property double z"]
    if extra:
        h += ["property uchar red"]
    h += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
    if extra:
        h += ["element edge 1", "property int vertex1", "property int vertex2"]
    h += ["end_header"]
    body = "".join(f"{num(p[0])} {num(p[1])} {num(p[2])}" + (" 200" if extra else "") + "\n" for p in pos)
    body += "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)
    if extra:
        body += "0 1\n"
    return ("\n".join(h) + "\n" + body).encode()


def ply_binary(pos, faces, big_endian, float_type="float", count_type="uchar", index_type="int", extra=False):
    e = ">" if big_endian else "<"
    codes = {"float": "f", "double": "d", "uchar": "B", "ushort": "H", "uint": "I", "int": "i", "short": "h"}
    h = ["ply", f"format binary_{'big' if big_endian else 'little'}_endian 1.0", f"element vertex {len(pos)}"]
    if extra:
        h += ["property short confidence"]
    h += [f"property {float_type} x", f"property {float_type} y", f"property {float_type} z"]
    h += [f"element face {len(faces)}", f"property list {count_type} {index_type} vertex_indices"]
    if extra:
        h += ["property list uchar float texcoord"]
    h += ["end_header"]
    out = bytearray(("\n".join(h) + "\n").encode())
    for p in pos:
        if extra:
            out += struct.pack(e + "h", 7)
        out += struct.pack(e + codes[float_type] * 3, *p)
    for f in faces:
        out += struct.pack(e + codes[count_type], len(f))
        out += struct.pack(e + codes[index_type] * len(f), *f)
        if extra:
            out += struct.pack(e + "Bff", 2, 0.25, 0.75)
    return bytes(out)


# ---- OFF ---------------------------------------------------------------------

def off_variants(pos, faces):
    plain = f"OFF\n{len(pos)} {len(faces)} 0\n"
    plain += "".join(f"{num(p[0])} {num(p[1])} {num(p[2])}\n" for p in pos)
    plain += "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)
    yield "plain", plain
    coff = f"# seed\nCOFF\n\n{len(pos)} {len(faces)} {2 * len(faces)}\n"
    coff += "".join(f"{p[0]} {p[1]} {p[2]} 255 0 0 255  # v\n" for p in pos)
    coff += "".join(f"{len(f)} " + " ".join(map(str, f)) + " 0.5 0.5 0.5\n" for f in faces)
    yield "coff", coff
    yield "counts_inline", plain.replace("OFF\n", "OFF ", 1)


# ---- fuzz_polygons encoding ---------------------------------------------------

def polygons_seed(pos, faces, flags):
    out = bytearray(struct.pack("<BH", flags, len(pos)))
    for p in pos:
        out += struct.pack("<3h", *(max(-32767, min(32767, round(x * 64))) for x in p))
    out += struct.pack("<H", len(faces))
    for f in faces:
        out += struct.pack("<B", len(f)) + struct.pack(f"<{len(f)}H", *f)
    return bytes(out)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = Path(sys.argv[1])
    dirs = {k: root / k for k in ("obj", "ply", "off", "polygons", "ops")}
    for d in dirs.values():
        d.mkdir(parents=True, exist_ok=True)

    for name, (pos, faces) in SHAPES.items():
        for variant, text in obj_variants(pos, faces):
            (dirs["obj"] / f"{name}_{variant}.obj").write_text(text)
        for variant, text in off_variants(pos, faces):
            (dirs["off"] / f"{name}_{variant}.off").write_text(text)
        (dirs["ply"] / f"{name}_ascii.ply").write_bytes(ply_ascii(pos, faces))
        (dirs["ply"] / f"{name}_ascii_extra.ply").write_bytes(ply_ascii(pos, faces, extra=True))
        (dirs["ply"] / f"{name}_le.ply").write_bytes(ply_binary(pos, faces, False))
        (dirs["ply"] / f"{name}_be_double.ply").write_bytes(
            ply_binary(pos, faces, True, "double", "uint", "uint", extra=True))
        (dirs["ply"] / f"{name}_le_short.ply").write_bytes(
            ply_binary(pos, faces, False, "float", "ushort", "short"))
        # Seed edge (flag bit 0) on the first face's first edge, as rib and as
        # spine, each saved in another format (bits 2-3).
        for flags in (0, 1 | 4, 3 | 8):
            (dirs["polygons"] / f"{name}_{flags}.bin").write_bytes(polygons_seed(pos, faces, flags))

    # The bad-input corpus: each reader's error paths.
    for f in sorted((HERE.parent / "bad_input").iterdir()):
        ext = f.suffix[1:]
        if ext in ("obj", "ply", "off"):
            (dirs[ext] / f"bad_{f.name}").write_bytes(f.read_bytes())

    # Operation sequences: a fixture (selector, two parameters) and opcodes
    # with operands (fuzz_ops reads operands as it needs them; any bytes work).
    rng = random.Random(20261217)
    for k in range(48):
        seq = bytearray([k % 6, rng.randrange(256), rng.randrange(256)])
        for _ in range(rng.randrange(4, 40)):
            seq.append(rng.randrange(18))
            seq += bytes(rng.randrange(256) for _ in range(8))
        (dirs["ops"] / f"ops_{k:02d}.bin").write_bytes(bytes(seq))
    # Refine, then undo/redo (opcodes 0, 6, 7), on each fixture.
    for k in range(6):
        (dirs["ops"] / f"refine_undo_{k}.bin").write_bytes(
            bytes([k, 3, 2, 0, 0, 1, 128, 6, 7, 1, 0, 2, 128, 6, 6, 7, 7, 2, 0, 0]))
    count = sum(len(list(d.iterdir())) for d in dirs.values())
    print(f"wrote {count} seed files under {root}")


if __name__ == "__main__":
    main()
