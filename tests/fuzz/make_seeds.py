#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/): small copies of what
tests/data and apps/phantom-hmd/scenes hold, cut down where the originals are large (a fuzzer
mutates a few kB far faster than a few MB), and a few files in each format written here from the
format's definition where tests/data has none small enough (EXR, glTF, a binary PLY, a bake file).
Run from anywhere; it rewrites the corpus directories."""
import base64, json, pathlib, shutil, struct, zlib

root = pathlib.Path(__file__).resolve().parents[2]
corpus = root / "tests/fuzz/corpus"
data = root / "tests/data"
scenes = root / "apps/phantom-hmd/scenes"


def out(target, name, content):
    d = corpus / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(content if isinstance(content, bytes) else content.encode())


def scene_seeds():
    for f in ("demo.json", "lit_demo.json"):
        out("scene", f, (scenes / f).read_bytes())
    out("scene", "minimal.json", json.dumps({"version": 1, "camera": {"calibration": "demo"}}))


# A tetrahedron, the smallest closed mesh.
TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def obj_seeds():
    lines = (scenes / "table.obj").read_text().splitlines()
    vs = [l for l in lines if l.startswith("v ")][:25]
    fs = [l for l in lines if l.startswith("f ") and all(int(t.split("/")[0]) <= 25 for t in l.split()[1:])]
    out("mesh_obj", "table_corner.obj", "\n".join(vs + fs) + "\n")
    bunny = (data / "meshes/probulator_bunny.obj").read_text().splitlines()
    out("mesh_obj", "bunny_head.obj", "\n".join(bunny[:60]) + "\n")
    out("mesh_obj", "tetra_normals_uv.obj",
        "".join(f"v {x} {y} {z}\n" for x, y, z in TETRA_V) + "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n" +
        "".join(f"f {a+1}/1/1 {b+1}/2/1 {c+1}/3/1\n" for a, b, c in TETRA_F) + "f 1 2 3 4\n")


def ply_seeds():
    out("mesh_ply", "stanford_bun_zipper_res4.ply", (data / "meshes/stanford_bun_zipper_res4.ply").read_bytes())
    head = "ply\nformat {}\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n" \
           "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    out("mesh_ply", "tetra_ascii.ply", head.format("ascii 1.0") + "".join(f"{x} {y} {z}\n" for x, y, z in TETRA_V) +
        "".join(f"3 {a} {b} {c}\n" for a, b, c in TETRA_F))
    for order, fmt in (("<", "binary_little_endian 1.0"), (">", "binary_big_endian 1.0")):
        body = b"".join(struct.pack(order + "3f", *v) for v in TETRA_V)
        body += b"".join(struct.pack(order + "B3i", 3, *f) for f in TETRA_F)
        out("mesh_ply", f"tetra_{fmt.split()[0]}.ply", head.format(fmt).encode() + body)


def gltf_seeds():
    positions = b"".join(struct.pack("<3f", *v) for v in TETRA_V)
    indices = b"".join(struct.pack("<3H", *f) for f in TETRA_F)
    buffer = positions + indices
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "translation": [0, 0.5, 0]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(buffer),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 1]},
                      {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}],
    }
    out("mesh_gltf", "tetra.gltf", json.dumps(doc, indent=1))


def fnv1a(b):
    h = 0xcbf29ce484222325
    for c in b:
        h = ((h ^ c) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def bake_seeds():
    # engine/bake/transfer_file.h: an order-2 shadowed object bake of 4 vertices, and a receiver shard.
    for name, kind, shard, count, occluder in (("object.bake", 0, (0, 1), 4, 0), ("receiver_shard.bake", 1, (1, 2), 2, 77)):
        floats = 4 if kind == 0 else 9
        head = b"PHNTBAKE" + struct.pack("<7If", 1, kind, 1, 2, 64, 1, 1, 0.7) + \
            struct.pack("<6Q", 1, 4, shard[0] * count, count, 0x1234, occluder) + struct.pack("<3I", shard[0], shard[1], floats)
        payload = struct.pack(f"<{count * floats}f", *[0.25 * (i % 5) for i in range(count * floats)])
        body = head + payload
        out("bake_file", name, body + struct.pack("<Q", fnv1a(body)))


def radiance_decode(raw):
    """The pixels of a run-length encoded Radiance file (the layout stb_image_write writes)."""
    header, _, rest = raw.partition(b"\n\n")
    dims, _, rest = rest.partition(b"\n")
    _, h, _, w = dims.split()
    h, w = int(h), int(w)
    rows, pos = [], 0
    for _ in range(h):
        pos += 4
        chans = []
        for _c in range(4):
            vals = []
            while len(vals) < w:
                n = rest[pos]; pos += 1
                if n > 128:
                    vals += [rest[pos]] * (n - 128); pos += 1
                else:
                    vals += list(rest[pos:pos + n]); pos += n
            chans.append(vals)
        rows.append(list(zip(*chans)))
    return header, w, h, rows


def rgbe_float(p):
    return [0.0] * 3 if p[3] == 0 else [c * 2.0 ** (p[3] - 136) for c in p[:3]]


def float_rgbe(c):
    m = max(c)
    if m < 1e-32:
        return (0, 0, 0, 0)
    e = 0
    while m >= 1.0:
        m /= 2; e += 1
    while m < 0.5:
        m *= 2; e -= 1
    scale = 256.0 * 2.0 ** -e
    return tuple(min(255, int(v * scale)) for v in c) + (e + 128,)


def radiance_encode(w, h, pixels, rle):
    head = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + f"-Y {h} +X {w}\n".encode()
    body = b""
    for row in pixels:
        if not rle:
            body += b"".join(bytes(p) for p in row)
            continue
        body += bytes((2, 2, w >> 8, w & 255))
        for c in range(4):
            vals = [p[c] for p in row]
            i = 0
            while i < w:
                j = i
                while j < w and j - i < 127 and vals[j] == vals[i]:
                    j += 1
                if j - i >= 3:
                    body += bytes((128 + j - i, vals[i])); i = j
                else:
                    n = min(128, w - i)
                    body += bytes((n,)) + bytes(vals[i:i + n]); i += n
    return head + body


def uffizi_box_filtered(f):
    """probulator_uffizi.hdr (256x128) box-filtered by f x f: rows of linear RGB triples."""
    _, w, h, rows = radiance_decode((data / "hdr/probulator_uffizi.hdr").read_bytes())
    small = []
    for y in range(h // f):
        row = []
        for x in range(w // f):
            acc = [0.0] * 3
            for dy in range(f):
                for dx in range(f):
                    acc = [a + b for a, b in zip(acc, rgbe_float(rows[y * f + dy][x * f + dx]))]
            row.append([a / (f * f) for a in acc])
        small.append(row)
    return w // f, h // f, small


def hdr_seeds():
    w, h, linear = uffizi_box_filtered(8)  # 256x128 -> 32x16
    small = [[float_rgbe(px) for px in row] for row in linear]
    out("probe_hdr", "uffizi_32x16_rle.hdr", radiance_encode(w, h, small, True))
    out("probe_hdr", "uffizi_32x16_flat.hdr", radiance_encode(w, h, small, False))


def exr_seeds():
    # OpenEXR's scanline layout, uncompressed: a 16x8 lat-long (half), and an 4x24 cube strip
    # (float) with the envmap attribute.
    def attr(name, kind, value):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value

    def exr(w, h, pixel_type, envmap, colour):
        size = 2 if pixel_type == 1 else 4
        chans = b"".join(c.encode() + b"\0" + struct.pack("<iBBBBii", pixel_type, 0, 0, 0, 0, 1, 1) for c in "BGR") + b"\0"
        box = struct.pack("<4i", 0, 0, w - 1, h - 1)
        header = attr("channels", "chlist", chans) + attr("compression", "compression", b"\0") + \
            attr("dataWindow", "box2i", box) + attr("displayWindow", "box2i", box) + \
            attr("lineOrder", "lineOrder", b"\0") + attr("pixelAspectRatio", "float", struct.pack("<f", 1)) + \
            attr("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0)) + attr("screenWindowWidth", "float", struct.pack("<f", 1))
        if envmap is not None:
            header += attr("envmap", "envmap", bytes((envmap,)))
        header += b"\0"
        fmt = "<e" if pixel_type == 1 else "<f"
        lines = []
        for y in range(h):
            data_ = b"".join(struct.pack(fmt, colour(x, y, c)) for c in (2, 1, 0) for x in range(w))
            lines.append(struct.pack("<ii", y, len(data_)) + data_)
        start = 8 + len(header) + 8 * h
        offsets, pos = [], start
        for l in lines:
            offsets.append(pos); pos += len(l)
        return b"\x76\x2f\x31\x01" + struct.pack("<I", 2) + header + b"".join(struct.pack("<Q", o) for o in offsets) + b"".join(lines)

    sky = lambda x, y, c: (0.2 + 0.1 * c) * (1.0 + (8 - y) / 4.0) + (20.0 if (x, y) == (5, 2) else 0.0)
    out("probe_exr", "sky_latlong_16x8_half.exr", exr(16, 8, 1, None, sky))
    out("probe_exr", "cube_4x24_float.exr", exr(4, 24, 2, 1, lambda x, y, c: 0.1 * (y // 4 + 1) + 0.05 * c))
    out("probe_exr", "latlong_attr_8x4_float.exr", exr(8, 4, 2, 0, sky))


def calibration_seeds():
    out("calibration", "left_intrinsics.yml", (data / "calib/left_intrinsics.yml").read_bytes())
    out("calibration", "intrinsics.xml",
        '<?xml version="1.0"?>\n<opencv_storage>\n<image_width>640</image_width>\n<image_height>480</image_height>\n'
        '<camera_matrix type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt>\n'
        '<data>535.9 0. 342.3 0. 535.9 235.6 0. 0. 1.</data></camera_matrix>\n'
        '<distortion_coefficients type_id="opencv-matrix"><rows>1</rows><cols>4</cols><dt>d</dt>\n'
        '<data>-0.26 -0.04 0.0018 -0.0003</data></distortion_coefficients>\n</opencv_storage>\n')
    out("calibration", "intrinsics.json", json.dumps({
        "image_width": 640, "image_height": 480,
        "camera_matrix": {"type_id": "opencv-matrix", "rows": 3, "cols": 3, "dt": "d",
                          "data": [535.9, 0, 342.3, 0, 535.9, 235.6, 0, 0, 1]}}))


def cli_seeds():
    # The first byte picks the program (tests/fuzz/fuzz_input.h): 0 phantom-hmd, 1 phantom-bake, 2 phantom-trace.
    seeds = {
        "hmd_scene": (0, ["--scene", "apps/phantom-hmd/scenes/lit_demo.json", "--frames", "300", "--stats", "s.json", "--validate"]),
        "hmd_demo": (0, ["--frames", "100", "--size", "320x240", "--stereo", "--dump-graph", "g.dot", "--frames-in-flight", "3"]),
        "hmd_tracking": (0, ["--scene", "demo.json", "--input", "cam:0", "--tracking", "latest", "--tracking-nice", "5", "--pace",
                             "30", "--decimate", "2", "--sigma", "0.8", "--quality", "fast"]),
        "bake_mesh": (1, ["bunny.obj", "--out", "bunny.bake", "--order", "5", "--samples", "1024", "--threads", "2", "--shard", "0/4"]),
        "bake_receiver": (1, ["bunny.obj", "--receiver", "table.obj", "--out", "table.bake", "--transfer", "interreflected",
                              "--albedo", "0.5", "--bounces", "2"]),
        "bake_probe": (1, ["probe", "probulator_uffizi.hdr", "--order", "3", "--window", "hanning", "--sun-threshold", "0.5", "--json"]),
        "bake_merge": (1, ["merge", "a.bake", "b.bake", "--out", "m.bake"]),
        "bake_info": (1, ["info", "bunny.bake"]),
        "trace_detect": (2, ["detect", "--image", "tag.png", "--tag-size", "0.16", "--fx", "576", "--fy", "576", "--cx", "320", "--cy", "240"]),
        "trace_calibrate": (2, ["calibrate", "--board", "9x6", "--square", "0.025", "left01.jpg", "left02.jpg", "--out", "c.yml"]),
        "trace_phantom": (2, ["phantom", "--image", "tag.png", "--tag-size", "0.16", "--calib", "c.yml", "--polygon",
                              "10,10 100,10 100,100", "--subdivide", "0.01", "--out", "p.obj"]),
    }
    for name, (program, arguments) in seeds.items():
        out("cli", name, bytes([program]) + "\n".join(arguments).encode())


def pfm_seeds():
    w, h, small = uffizi_box_filtered(16)  # 256x128 -> 16x8
    # PFM stores rows bottom to top; a negative scale means little-endian.
    rgb = b"".join(struct.pack("<3f", *px) for row in reversed(small) for px in row)
    out("probe_pfm", "uffizi_16x8_rgb_le.pfm", b"PF\n%d %d\n-1.0\n" % (w, h) + rgb)
    grey = b"".join(struct.pack(">f", sum(px) / 3) for row in reversed(small) for px in row)
    out("probe_pfm", "uffizi_16x8_grey_be.pfm", b"Pf\n%d %d\n1.0\n" % (w, h) + grey)


def stereo_calibration_seeds():
    # OpenCV's stereo_calib sample's intrinsics of its left/right set, with an R and T of the kind
    # stereoCalibrate gives for it, as engine/track/stereo_calibration.h reads them.
    fields = [("M1", 3, 3, [534.80326845051309, 0, 335.68643204394891, 0, 534.80326845051309, 240.66183054066337, 0, 0, 1]),
              ("D1", 1, 5, [0.29589439552724328, -1.0354662043042675, 0, 0, 0]),
              ("M2", 3, 3, [534.80326845051309, 0, 334.55744527912015, 0, 534.80326845051309, 242.05324573376600, 0, 0, 1]),
              ("D2", 1, 5, [-0.16916358306948096, -0.11214173641213163, 0, 0, 0]),
              ("R", 3, 3, [1, 0, 0, 0, 1, 0, 0, 0, 1]),
              ("T", 3, 1, [-0.033, 0.0001, 0.0002])]
    yml = "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
    xml = '<?xml version="1.0"?>\n<opencv_storage>\n<image_width>640</image_width>\n<image_height>480</image_height>\n'
    for name, r, c, values in fields:
        text = ", ".join(repr(float(v)) for v in values)
        yml += f"{name}: !!opencv-matrix\n   rows: {r}\n   cols: {c}\n   dt: d\n   data: [ {text} ]\n"
        xml += (f'<{name} type_id="opencv-matrix"><rows>{r}</rows><cols>{c}</cols><dt>d</dt>\n'
                f'<data>{" ".join(repr(float(v)) for v in values)}</data></{name}>\n')
    out("stereo_calibration", "stereo.yml", yml + "rms_left: 0.2\nrms_right: 0.3\n")
    out("stereo_calibration", "stereo.xml", xml + "</opencv_storage>\n")


for target in ("scene", "mesh_obj", "mesh_ply", "mesh_gltf", "bake_file", "probe_exr", "probe_hdr", "probe_pfm", "calibration",
               "stereo_calibration", "cli"):
    shutil.rmtree(corpus / target, ignore_errors=True)
scene_seeds(); obj_seeds(); ply_seeds(); gltf_seeds(); bake_seeds(); hdr_seeds(); exr_seeds(); calibration_seeds(); cli_seeds()
pfm_seeds(); stereo_calibration_seeds()
