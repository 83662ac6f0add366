#!/usr/bin/python3
"""Writes tests/corpus/cases/: malformed point clouds, scenarios and robot models, each with the
exit code and a fragment of the message graspsim must give (cases.tsv). The files are committed;
rerun this after changing it:  tests/corpus/make_corpus.py

cases.tsv columns: file (relative to cases/), command (perceive | run | replay), expected exit code,
expected fragment of the output. run_corpus.sh runs them all under memory and time limits.
"""
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "cases")
ROOT = os.path.dirname(os.path.dirname(HERE))
cases = []


def put(name, data, command, code, fragment):
    path = os.path.join(OUT, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    assert "\t" not in fragment and "\n" not in fragment
    cases.append((name, command, code, fragment))


# ---- PCD ---------------------------------------------------------------------------------------

def pcd_header(fields="x y z rgb", size="4 4 4 4", type_="F F F F", count="1 1 1 1", width=2, height=2,
               points=None, data="ascii", extra=""):
    points = width * height if points is None else points
    return (f"# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {type_}\nCOUNT {count}\n"
            f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {points}\n{extra}DATA {data}\n")


def xyzrgb(n):
    return b"".join(struct.pack("<fffI", i, i + 0.5, 1.0, 0x00ff0000) for i in range(n))


def pcd():
    p = "pcd/"
    ascii4 = "1 2 3 0\n4 5 6 0\n7 8 9 0\n1 1 1 0\n"
    put(p + "empty.pcd", "", "perceive", 2, "header ends without a DATA line")
    put(p + "no_data_line.pcd", pcd_header().split("DATA")[0], "perceive", 2, "header ends without a DATA line")
    put(p + "unknown_keyword.pcd", pcd_header(extra="COLOR 1\n") + ascii4, "perceive", 2, "unknown header keyword 'COLOR'")
    put(p + "unknown_data.pcd", pcd_header(data="binary_zstd"), "perceive", 2, "unknown DATA 'binary_zstd'")
    put(p + "data_missing_word.pcd", pcd_header(data=""), "perceive", 2, "unknown DATA ''")
    put(p + "no_fields.pcd", pcd_header().replace("FIELDS x y z rgb\n", ""), "perceive", 2, "")
    put(p + "fields_empty.pcd", pcd_header(fields=""), "perceive", 2, "FIELDS lists no field")
    put(p + "no_xyz.pcd", pcd_header(fields="a b c d") + ascii4, "perceive", 2, "FIELDS lacks x, y or z")
    put(p + "x_is_int.pcd", pcd_header(type_="I F F F") + ascii4, "perceive", 2, "field x must be a single 4-byte float")
    put(p + "x_is_double.pcd", pcd_header(size="8 4 4 4") + ascii4, "perceive", 2, "field x must be a single 4-byte float")
    put(p + "x_count_2.pcd", pcd_header(count="2 1 1 1") + ascii4, "perceive", 2, "field x must be a single 4-byte float")
    for i, (k, v, msg) in enumerate([
            ("SIZE", "4 4 4", "SIZE has 3 entries but FIELDS has 4"),
            ("SIZE", "4 4 4 4 4", "SIZE has 5 entries but FIELDS has 4"),
            ("SIZE", "4 4 4 3", "field size must be 1, 2, 4 or 8"),
            ("SIZE", "4 4 4 0", "field size must be 1, 2, 4 or 8"),
            ("SIZE", "4 4 4 -4", "field size must be 1, 2, 4 or 8"),
            ("SIZE", "4 4 4 four", "expected an integer, got 'four'"),
            ("TYPE", "F F F", "TYPE has 3 entries but FIELDS has 4"),
            ("TYPE", "F F F X", "field type must be I, U or F, got 'X'"),
            ("TYPE", "F F F float", "field type must be I, U or F, got 'float'"),
            ("COUNT", "1 1 1", "COUNT has 3 entries but FIELDS has 4"),
            ("COUNT", "1 1 1 0", "field count must be in [1, 65536]"),
            ("COUNT", "1 1 1 -1", "field count must be in [1, 65536]"),
            ("COUNT", "1 1 1 65537", "field count must be in [1, 65536]"),
            ("COUNT", "1 1 1 536870912", "field count must be in [1, 65536]"),
            ("COUNT", "1 1 1 99999999999", "expected an integer, got '99999999999'"),
            ("COUNT", "1 1 1 1.5", "expected an integer, got '1.5'")]):
        put(f"{p}header_{k.lower()}_{i}.pcd", pcd_header(**{{"SIZE": "size", "TYPE": "type_", "COUNT": "count"}[k]: v})
            + ascii4, "perceive", 2, msg)
    for name, width, height, points, msg in [
            ("width_negative", -1, 2, None, "WIDTH must not be negative"),
            ("height_negative", 2, -2, None, "HEIGHT must not be negative"),
            ("width_word", "two", 2, None, "expected an integer, got 'two'"),
            ("width_huge", 2000000000, 1, None, "more than the limit of 50000000 points"),
            ("width_x_height_huge", 65536, 65536, None, "WIDTH x HEIGHT 65536 x 65536 is more than the limit"),
            ("width_int_overflow", 4294967297, 1, None, "expected an integer, got '4294967297'"),
            ("points_mismatch", 2, 2, 5, "POINTS 5 != WIDTH x HEIGHT 2 x 2"),
            ("points_negative", 2, 2, -4, "POINTS must not be negative"),
            ("points_huge", 2, 2, 2147483647, "POINTS 2147483647 != WIDTH x HEIGHT")]:
        text = pcd_header(width=width, height=height, points="P")
        text = text.replace("POINTS P\n", "" if points is None else f"POINTS {points}\n")
        put(p + name + ".pcd", text + ascii4, "perceive", 2, msg)
    put(p + "width_twice.pcd", pcd_header().replace("WIDTH 2\n", "WIDTH 2 3\n"), "perceive", 2, "WIDTH takes one integer")
    # ascii bodies
    put(p + "ascii_few_lines.pcd", pcd_header() + "1 2 3 0\n", "perceive", 2, "file ends at point 1 of 4")
    put(p + "ascii_no_lines.pcd", pcd_header(), "perceive", 2, "file ends at point 0 of 4")
    put(p + "ascii_short_line.pcd", pcd_header() + "1 2 3 0\n4 5 6\n7 8 9 0\n1 1 1 0\n", "perceive", 2,
        "point 1: bad or missing value for field 'rgb'")
    put(p + "ascii_long_line.pcd", pcd_header() + "1 2 3 0 9\n4 5 6 0\n7 8 9 0\n1 1 1 0\n", "perceive", 2,
        "point 0: more values than FIELDS declares")
    put(p + "ascii_word.pcd", pcd_header() + "1 two 3 0\n4 5 6 0\n7 8 9 0\n1 1 1 0\n", "perceive", 2,
        "point 0: bad or missing value for field 'y'")
    put(p + "ascii_wide_few_lines.pcd", pcd_header(width=40000000, height=1) + "1 2 3 0\n" * 10, "perceive", 2,
        "file ends at point 10 of 40000000")
    put(p + "ascii_million_claimed.pcd", pcd_header(width=1000, height=1000) + ascii4, "perceive", 2,
        "file ends at point 4 of 1000000")
    for i, junk in enumerate(["1e999", "nan(", "--1", "0x10", "1,5", "+-2", "1..2", "\x00"]):
        put(f"{p}ascii_junk_{i}.pcd", pcd_header() + f"1 {junk} 3 0\n4 5 6 0\n7 8 9 0\n1 1 1 0\n", "perceive", 2,
            "point 0: bad or missing value for field 'y'")
    # binary bodies
    put(p + "binary_empty_body.pcd", pcd_header(data="binary"), "perceive", 2, "file truncated (64 data bytes expected, 0 present)")
    for cut in [1, 15, 16, 17, 63]:
        put(f"{p}binary_cut_{cut}.pcd", (pcd_header(data="binary").encode() + xyzrgb(4))[:-cut], "perceive", 2,
            "file truncated (64 data bytes expected")
    put(p + "binary_huge_claim.pcd", pcd_header(width=40000000, height=1, data="binary").encode() + xyzrgb(4),
        "perceive", 2, "file truncated (640000000 data bytes expected, 64 present)")
    put(p + "binary_wrap_count.pcd", pcd_header(fields="x y z pad", size="4 4 4 8", count="1 1 1 536870912",
                                                width=8, height=1, data="binary").encode() + bytes(64),
        "perceive", 2, "field count must be in [1, 65536]")
    put(p + "binary_big_point.pcd", pcd_header(fields="x y z a b", size="4 4 4 8 8", type_="F F F F F",
                                               count="1 1 1 65536 65536", width=1, height=1, data="binary"),
        "perceive", 2, "a point of 1048588 bytes is more than the limit of 1048576")
    # binary_compressed bodies
    words = lambda c, u: struct.pack("<II", c, u)
    put(p + "compressed_no_words.pcd", pcd_header(data="binary_compressed") + "abc", "perceive", 2,
        "file truncated before the binary_compressed size words")
    put(p + "compressed_wrong_size.pcd", pcd_header(data="binary_compressed").encode() + words(10, 60) + bytes(10),
        "perceive", 2, "binary_compressed holds 60 bytes, FIELDS x POINTS needs 64")
    put(p + "compressed_truncated.pcd", pcd_header(data="binary_compressed").encode() + words(100, 64) + bytes(10),
        "perceive", 2, "file truncated (100 compressed bytes declared, 10 present)")
    put(p + "compressed_4gb_claim.pcd", pcd_header(width=40000000, height=1, data="binary_compressed").encode()
        + words(16, 640000000) + bytes(16), "perceive", 2, "16 bytes of LZF cannot hold 640000000")
    put(p + "compressed_wrap.pcd", pcd_header(fields="x y z pad", size="4 4 4 8", count="1 1 1 536870912",
                                              width=8, height=1, data="binary_compressed").encode() + words(16, 0)
        + bytes(16), "perceive", 2, "field count must be in [1, 65536]")
    for i, body in enumerate([b"\xe0\xff", b"\x1f" + b"A" * 5, b"\x20\x00", b"\xff" * 16, b"\x00"]):
        put(f"{p}compressed_corrupt_{i}.pcd", pcd_header(data="binary_compressed").encode() + words(len(body), 64)
            + body, "perceive", 2, "corrupt")


# ---- PLY ---------------------------------------------------------------------------------------

def ply_header(fmt="ascii", count="3", props="property float x\nproperty float y\nproperty float z\n", extra=""):
    return f"ply\nformat {fmt} 1.0\n{extra}element vertex {count}\n{props}end_header\n"


def ply():
    p = "ply/"
    body3 = "1 2 3\n4 5 6\n7 8 9\n"
    put(p + "empty.ply", "", "perceive", 2, "header ends before 'end_header'")
    put(p + "not_ply.ply", "PLY\nformat ascii 1.0\n", "perceive", 2, "not a PLY file")
    put(p + "no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", "perceive", 2, "header ends before 'end_header'")
    put(p + "no_format.ply", "ply\nelement vertex 1\nproperty float x\nend_header\n1\n", "perceive", 2, "no 'format' line")
    put(p + "big_endian.ply", ply_header(fmt="binary_big_endian"), "perceive", 2, "unsupported format 'binary_big_endian'")
    put(p + "format_word.ply", ply_header(fmt="text"), "perceive", 2, "unsupported format 'text'")
    put(p + "unknown_keyword.ply", ply_header(extra="colour red\n") + body3, "perceive", 2, "unknown header keyword 'colour'")
    # Found by fuzz/ply_fuzz (CI, session 6): a colour beyond uint8_t was an undefined conversion.
    rgb_header = ("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n")
    put(p + "fuzz_colour_out_of_range.ply", rgb_header + "1 2 3 4 5 6\n1 2 3 4 5 728280304404\n", "perceive", 2,
        ":12: error: colour value 7.2828e+11 is outside 0..255")
    put(p + "colour_negative.ply", rgb_header + "1 2 3 -1 5 6\n1 2 3 4 5 6\n", "perceive", 2,
        ":11: error: colour value -1 is outside 0..255")
    put(p + "colour_float_beyond.ply", rgb_header.replace("property uchar red", "property float red") +
        "1 2 3 300.5 5 6\n1 2 3 4 5 6\n", "perceive", 2, ":11: error: colour value 300.5 is outside 0..255")
    put(p + "property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", "perceive", 2,
        "property before any element")
    for i, count in enumerate(["1.5", "2300abc", "-1", "", "3 4", "0x10", "1e3", "99999999999999999999999"]):
        put(f"{p}count_{i}.ply", ply_header(count=count) + body3, "perceive", 2, "error:")
    put(p + "count_huge.ply", ply_header(fmt="binary_little_endian", count="4000000000") + "\0" * 12, "perceive", 2,
        "4000000000 vertices, more than the limit of 50000000")
    put(p + "count_beyond_file.ply", ply_header(fmt="binary_little_endian", count="40000000") + "\0" * 24, "perceive", 2,
        "element 'vertex' declares 40000000 records, more than the file's")
    put(p + "ascii_count_beyond_file.ply", ply_header(count="40000000") + body3, "perceive", 2,
        "file ends at vertex 3 of 40000000")
    for i, t in enumerate(["float128", "string", "list", "int64", ""]):
        put(f"{p}bad_type_{i}.ply", ply_header(props=f"property {t} x\nproperty float y\nproperty float z\n") + body3,
            "perceive", 2, "malformed property line")
    put(p + "bad_list.ply", ply_header(props="property list float int ids\nproperty float x\nproperty float y\n"
                                             "property float z\n") + body3, "perceive", 2, "malformed property line")
    put(p + "list_x.ply", ply_header(props="property list uchar float x\nproperty float y\nproperty float z\n") + body3,
        "perceive", 2, "vertex property 'x' is a list")
    put(p + "no_z.ply", ply_header(props="property float x\nproperty float y\n") + "1 2\n3 4\n5 6\n", "perceive", 2,
        "vertex element lacks x, y or z")
    put(p + "no_vertex.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int i\nend_header\n3 0 1 2\n",
        "perceive", 2, "no 'vertex' element")
    two = ("ply\nformat ascii 1.0\nelement vertex 2000\nproperty float x\nproperty float y\nproperty float z\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\nelement vertex 1\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n" + "1 2 3 4 5 6\n" * 2000 + "1 2 3\n")
    put(p + "two_vertex_elements.ply", two, "perceive", 2, "a second 'vertex' element")
    put(p + "two_vertex_elements_binary.ply", two.replace("format ascii", "format binary_little_endian").split(
        "end_header\n")[0] + "end_header\n" + "\0" * 30000, "perceive", 2, "a second 'vertex' element")
    put(p + "ascii_short_row.ply", ply_header() + "1 2 3\n4 5\n7 8 9\n", "perceive", 2, "vertex 1: expected a number for 'z'")
    put(p + "ascii_long_row.ply", ply_header() + "1 2 3\n4 5 6 7\n7 8 9\n", "perceive", 2,
        "vertex 1: more values than the header declares")
    put(p + "ascii_word.ply", ply_header() + "1 2 3\n4 five 6\n7 8 9\n", "perceive", 2, "vertex 1: expected a number for 'y'")
    put(p + "ascii_few_rows.ply", ply_header() + "1 2 3\n", "perceive", 2, "file ends at vertex 1 of 3")
    put(p + "ascii_list_short.ply", ply_header(props="property list uchar int ids\nproperty float x\nproperty float y\n"
                                                     "property float z\n", count="1") + "3 7 8\n", "perceive", 2,
        "list 'ids' is shorter than its length")
    put(p + "ascii_list_negative.ply", ply_header(props="property list char int ids\nproperty float x\n"
                                                        "property float y\nproperty float z\n", count="1")
        + "-3 1 2 3\n", "perceive", 2, "list length")
    put(p + "ascii_list_huge.ply", ply_header(props="property list uint int ids\nproperty float x\nproperty float y\n"
                                                    "property float z\n", count="1") + "4000000000 1 2 3\n",
        "perceive", 2, "is not a count the file can hold")
    put(p + "ascii_list_fraction.ply", ply_header(props="property list uchar int ids\nproperty float x\n"
                                                        "property float y\nproperty float z\n", count="1")
        + "1.5 1 2 3\n", "perceive", 2, "is not a count the file can hold")
    hdr = ply_header(fmt="binary_little_endian").encode()
    for cut in [1, 4, 12, 35]:
        put(f"{p}binary_cut_{cut}.ply", (hdr + struct.pack("<9f", *range(9)))[:-cut], "perceive", 2, "file truncated")
    lhdr = ply_header(fmt="binary_little_endian", count="1",
                      props="property list uint float ids\nproperty float x\nproperty float y\nproperty float z\n")
    put(p + "binary_list_huge.ply", lhdr.encode() + struct.pack("<I", 4000000000) + bytes(12), "perceive", 2,
        "is not a count the file can hold")
    put(p + "binary_list_past_end.ply", lhdr.encode() + struct.pack("<I", 1000) + bytes(12), "perceive", 2,
        "list length 1000 is not a count the file can hold")
    put(p + "binary_list_short.ply", lhdr.encode() + struct.pack("<I", 20) + bytes(12), "perceive", 2,
        "file truncated")
    fhdr = ("ply\nformat binary_little_endian 1.0\nelement face 100000000\nproperty list uchar int v\n"
            "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n")
    # Found by fuzz/ply_fuzz: an element of no properties and 7e15 records looped without end.
    ehdr = ("ply\nformat binary_little_endian 1.0\nelement junk 7282803036935334404\nelement face 2\n"
            "property list uchar int v\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
            "end_header\n")
    put(p + "fuzz_empty_element_huge.ply", ehdr.encode() + bytes([0, 0]) + struct.pack("<3f", 1, 2, 3), "perceive", 0,
        "0 objects")
    put(p + "binary_faces_first_huge.ply", fhdr.encode() + bytes(16), "perceive", 2,
        "element 'face' declares 100000000 records, more than the file's")


# ---- scenarios ---------------------------------------------------------------------------------

def scenarios():
    p = "scenario/"
    with open(os.path.join(ROOT, "scenarios", "pick_cylinder.yaml")) as f:
        base = f.read().replace("../models/", "../../../../models/")

    def edit(name, old, new, fragment, count=1, code=2, command="run"):
        assert old in base, old
        put(p + name + ".yaml", base.replace(old, new, count), command, code, fragment)

    edit("unknown_key", "    radius:", "    radus:", "unknown key 'objects[0].radus'")
    edit("unknown_top_key", "seed: 1\n", "seed: 1\nseeds: 2\n", "unknown key 'seeds'")
    edit("observers_number", "seed: 1\n", "seed: 1\nobservers: 7\n", "'observers' must be a list of 1 to 16 observer names")
    edit("observers_unregistered", "seed: 1\n", "seed: 1\nobservers: [nobody]\n",
         "'observers[0]': no observer is registered as 'nobody'")
    edit("observers_twice", "seed: 1\n", "seed: 1\nobservers: [a, a]\n", "the observer 'a' is named twice")
    edit("radius_word", "radius: {uniform: [0.025, 0.040]}", "radius: wide", "'objects[0].radius' must be")
    edit("radius_tiny", "radius: {uniform: [0.025, 0.040]}", "radius: 1e-300", "must be in [0.001, 1]")
    edit("radius_huge", "radius: {uniform: [0.025, 0.040]}", "radius: 1e300", "must be in [0.001, 1]")
    edit("radius_inf", "radius: {uniform: [0.025, 0.040]}", "radius: .inf", "'objects[0].radius' must be")
    edit("radius_nan", "radius: {uniform: [0.025, 0.040]}", "radius: .nan", "'objects[0].radius' must be")
    edit("radius_backwards", "radius: {uniform: [0.025, 0.040]}", "radius: {uniform: [0.04, 0.025]}", "radius")
    edit("radius_normal_wide", "radius: {uniform: [0.025, 0.040]}", "radius: {normal: [0.03, 0.02]}", "3 sigma")
    edit("radius_list", "radius: {uniform: [0.025, 0.040]}", "radius: [0.03]", "'objects[0].radius' must be")
    edit("radius_unknown_dist", "radius: {uniform: [0.025, 0.040]}", "radius: {gauss: [0.03, 0.001]}", "radius")
    edit("mass_tiny", "mass: {uniform: [0.2, 0.4]}", "mass: 1e-12", "must be in [0.001, 100]")
    edit("mass_negative", "mass: {uniform: [0.2, 0.4]}", "mass: -0.3", "must be in [0.001, 100]")
    edit("mass_huge", "mass: {uniform: [0.2, 0.4]}", "mass: 1e9", "must be in [0.001, 100]")
    edit("friction_zero", "friction: {uniform: [0.8, 1.2]}", "friction: 0", "'objects[0].friction' must be in (0, 10]")
    edit("friction_huge", "friction: {uniform: [0.8, 1.2]}", "friction: 1e6", "'objects[0].friction' must be in (0, 10]")
    edit("height_tiny", "height: {uniform: [0.08, 0.15]}", "height: 1e-9", "must be in [0.002, 2]")
    edit("table_height_huge", "height: 0.0 ", "height: 1e9 ", "'table.height' must be in [-10, 10]")
    edit("table_size_zero", "size: [1.1, 1.2]", "size: [0, 1.2]", "'table.size[0]' must be in [0.05, 10]")
    edit("table_size_huge", "size: [1.1, 1.2]", "size: [1e6, 1.2]", "'table.size[0]' must be in [0.05, 10]")
    edit("table_size_three", "size: [1.1, 1.2]", "size: [1.1, 1.2, 3]", "'table.size' must be a list of 2")
    edit("table_friction", "height: 0.0 ", "friction: 1.0\n  height: 0.0 ", "is not a table setting")
    edit("base_yaw_huge", "yaw_deg: 180}", "yaw_deg: 1e308}", "'robot.base.yaw_deg' must be in [-720, 720]")
    edit("base_far", "position: [0, 0, 0], yaw_deg", "position: [1e9, 0, 0], yaw_deg", "'robot.base.position[0]' must be in [-10, 10]")
    edit("base_under_table", "position: [0, 0, 0], yaw_deg", "position: [0.4, 0, -0.5], yaw_deg", "is below the table top")
    edit("home_short", "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]", "home: [0, 0, 0]", "'robot.home' must be a list of 6")
    edit("home_word", "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]", "home: up", "'robot.home' must be a list of 6")
    edit("home_seven_for_six", "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]", "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0, 0]",
         "'robot.home' must give one angle per arm joint: 7 values for the 6 joints")
    edit("gains_short", "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]",
         "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]\n  gains: {kp: [1, 2, 3], kd: [1, 2, 3]}",
         "'robot.gains.kp' must be a list of 6")
    edit("gains_inf", "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]",
         "home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]\n  gains: {kp: [1, 1, 1, 1, 1, .inf], kd: [1, 1, 1, 1, 1, 1]}",
         "'robot.gains.kp[5]' must be")
    edit("model_missing", "../../../../models/ur5e_gripper.xml", "../../../../models/nothing.xml", "robot.model")
    edit("model_directory", "../../../../models/ur5e_gripper.xml", "../../../../models", "robot.model")
    edit("grip_force_negative", "grip_force: 40 ", "grip_force: -40 ", "'gripper.grip_force' must be in (0, 100]")
    edit("grip_force_huge", "grip_force: 40 ", "grip_force: 1e5 ", "'gripper.grip_force' must be in (0, 100]")
    edit("camera_resolution_huge", "resolution: [640, 480]", "resolution: [65536, 65536]", "'cameras[0].resolution[0]' must be in [1, 4096]")
    edit("camera_resolution_16k", "resolution: [640, 480]", "resolution: [16384, 16384]", "must be in [1, 4096]")
    edit("camera_resolution_zero", "resolution: [640, 480]", "resolution: [0, 480]", "must be in [1, 4096]")
    edit("camera_resolution_fraction", "resolution: [640, 480]", "resolution: [640.5, 480]", "'cameras[0].resolution[0]' must be an integer")
    edit("camera_fovy_zero", "fovy_deg: 58", "fovy_deg: 0", "'cameras[0].fovy_deg' must be in (0, 180)")
    edit("camera_fovy_180", "fovy_deg: 58", "fovy_deg: 180", "'cameras[0].fovy_deg' must be in (0, 180)")
    edit("camera_far", "position: [1.1, 0.0, 0.65]", "position: [1e12, 0.0, 0.65]", "'cameras[0].position[0]' must be in [-10, 10]")
    edit("camera_near_far", "near: 0.1", "near: 5.0", "near")
    edit("camera_noise_key", "noise: {depth_sigma: 0.0, dropout: 0.0}", "noise: {sigma: 0.0}", "unknown key")
    edit("camera_dropout_one", "dropout: 0.0}", "dropout: 1.0}", "dropout")
    # Targets perception could not find: refused before an episode that perceives (the corpus
    # runs `run` with --oracle, which needs none of it), never a perception miss.
    edit("target_flat", "height: {uniform: [0.08, 0.15]}", "height: {uniform: [0.01, 0.15]}", "may be 10 mm tall", command="perceive")
    edit("target_camera_away", "look_at: [0.45, 0.0, 0.0]", "look_at: [0.45, 3.0, 0.0]", "outside the view of camera 'front'", command="perceive")
    edit("target_camera_narrow", "fovy_deg: 58", "fovy_deg: 5", "projects to pixel", command="perceive")
    edit("target_colour_twin", "cameras:\n", "  - {name: twin, shape: box, size: [0.05, 0.05, 0.1], mass: 0.3, "
         "position: [0.3, 0.4], color: [0.425, 0.125, 0.1, 1]}\ncameras:\n", "nearly the colour of object 'twin'", command="perceive")
    edit("task_type", "type: pick ", "type: grab ", "unknown task type 'grab'")
    edit("task_target", "target: can ", "target: cup ", "target")
    edit("task_retries_negative", "retries: 2 ", "retries: -1 ", "'task.retries'")
    edit("task_retries_fraction", "retries: 2 ", "retries: 1.5 ", "'task.retries' must be an integer")
    edit("task_lift_zero", "lift: 0.15 ", "lift: 0 ", "'task.lift' must be > 0")
    edit("success_min_lift_unreachable", "min_lift: 0.10 ", "min_lift: 0.5 ",
         "'success.min_lift' (0.5 m) is more than 'task.lift' (0.15 m)")
    edit("task_approach_backwards", "approach: {min: 0.10, max: 0.15}", "approach: {min: 0.20, max: 0.15}", "approach")
    edit("task_stages_for_pick", "retries: 2 ", "retries: 2\n  stages: [{type: current_state}]\n", "'task.stages' is only valid for type custom")
    edit("budget_negative", "sim_time_s: 30", "sim_time_s: -30", "'budgets.sim_time_s' must be > 0")
    edit("seed_negative", "seed: 1\n", "seed: -1\n", "seed")
    edit("seed_word", "seed: 1\n", "seed: one\n", "seed")
    edit("seed_huge_value", "seed: 1\n", "seed: " + "7" * 100000 + "x\n", "characters)")
    edit("name_quote", "  - name: can", '  - name: "c\\"an"', "'objects[0].name' must be a name")
    edit("name_markup", "  - name: can", "  - name: '<b>'", "'objects[0].name' must be a name")
    edit("name_space", "  - name: can", "  - name: 'a can'", "'objects[0].name' must be a name")
    edit("name_slash", "  - name: can", "  - name: ../can", "'objects[0].name' must be a name")
    edit("name_long", "  - name: can", "  - name: " + "c" * 65, "'objects[0].name' must be a name")
    edit("name_scenario", "name: pick_cylinder", "name: 'pick cylinder\"'", "'name' must be a name")
    edit("name_camera", "  - name: front", "  - name: 'front\"/><geom'", "'cameras[0].name' must be a name")
    for taken in ["table", "floor", "base_link", "shoulder_pan_joint", "finger_left_pad", "gripper_base", "wrist_3_joint"]:
        put(f"{p}name_taken_{taken}.yaml", base.replace("  - name: can", "  - name: " + taken).replace(
            "target: can ", "target: " + taken + " "), "run", 2, f"object name '{taken}' is also the name of")
    edit("unclosed_quote", "  - name: can", '  - name: "can', "is its closing quote missing?")
    edit("unclosed_single_quote", "    shape: cylinder", "    shape: 'cylinder", "is its closing quote missing?")
    put(p + "second_document.yaml", base + "---\nname: other\n", "run", 2, "a second YAML document")
    put(p + "only_separator.yaml", "---\n", "run", 2, "error")
    put(p + "empty.yaml", "", "run", 2, "error")
    put(p + "list_not_map.yaml", "- 1\n- 2\n", "run", 2, "error")
    put(p + "scalar.yaml", "hello\n", "run", 2, "error")
    put(p + "tab_indent.yaml", base.replace("  grip_force", "\tgrip_force"), "run", 2, "error")
    put(p + "bad_yaml.yaml", base.replace("objects:\n", "objects: [\n"), "run", 2, "YAML syntax error")
    put(p + "binary_garbage.yaml", bytes(range(256)) * 4, "run", 2, "error")
    put(p + "duplicate_key.yaml", base.replace("seed: 1\n", "seed: 1\nseed: 2\n"), "run", 2, "seed")
    # alias bombs and deep trees in a custom task
    custom = base.replace("  type: pick ", "  type: custom ")

    def stages_case(name, stages, fragment):
        put(p + name + ".yaml", custom.replace("  retries: 2 ", "  stages:\n" + stages + "  retries: 2 "), "run", 2, fragment)

    bomb = "    - &s0 {type: current_state}\n"
    for level in range(1, 10):
        prev = f"*s{level - 1}"
        bomb += f"    - &s{level} {{type: serial, children: [{', '.join([prev] * 10)}]}}\n"
    stages_case("alias_bomb_stages", bomb, "the task has more than 1000 stages")
    stages_case("deep_stages", "    - " + "{type: serial, children: [" * 40 + "{type: current_state}" + "]}" * 40 + "\n",
                "stages nested deeper than 32 levels")
    stages_case("unknown_stage", "    - {type: teleport}\n", "unknown stage type 'teleport'")
    stages_case("empty_children", "    - {type: serial, children: []}\n", "must be a non-empty list of stages")
    stages_case("generate_outside", "    - {type: generate_grasps}\n", "generate_grasps")
    stages_case("gripper_width_number", "    - {type: gripper, width: 0.05}\n", "width")
    stages_case("connect_planner", "    - {type: connect, planner: AStar}\n", "planner")
    stages_case("stage_list_scalar", "    - current_state\n", "error")
    big_list = "".join("    - {type: current_state}\n" for _ in range(1001))
    stages_case("thousand_stages", big_list, "the task has more than 1000 stages")
    # Every value of the bundled scenario, one at a time, replaced by a null, by a map, and
    # (numbers only) by a word: each is an error naming its key, never a silent default.
    import re
    lines = base.split("\n")
    for i, line in enumerate(lines):
        m = re.match(r"^(\s*)(- )?(\w+): (.+?)(\s+#.*)?$", line)
        if not m or m.group(4).startswith("&"):
            continue
        indent, dash, key, value = m.group(1), m.group(2) or "", m.group(3), m.group(4)
        for tag, new in [("null", "~"), ("map", "{zz: 1}")] + ([("word", "zzz")] if re.match(r"^[-\d\[{]", value) else []):
            text = "\n".join(lines[:i] + [f"{indent}{dash}{key}: {new}"] + lines[i + 1:])
            put(f"{p}value_{i + 1:03d}_{key}_{tag}.yaml", text, "run", 2, key)
    # Found by fuzz/scenario_fuzz: yaml-cpp 0.7 loops without end on a line that starts with ','
    # outside a flow collection.
    put(p + "fuzz_leading_comma.yaml", ", 0.0, 0.65]", "run", 2, "1:1: error: YAML syntax error: a ',' outside [ ] or { }")
    put(p + "fuzz_comma_after_comments.yaml", "# a comment\n\n  ,", "run", 2, "3:3: error: YAML syntax error")
    put(p + "fuzz_comma_second_document.yaml", base + "...\n,\n", "run", 2, "a ',' outside [ ] or { }")
    put(p + "fuzz_comma_after_flow.yaml", " {normal: [mean, sigma]}, drawn once per  wrist_3\ngripper:", "run", 2,
        "1:25: error: YAML syntax error: a ',' outside [ ] or { }")
    put(p + "fuzz_comma_in_block.yaml", "    mass: 0.3\n  , yaw_deg: 180}0  # the UR base frame t to the table", "run", 2,
        "2:3: error: YAML syntax error: a ',' outside [ ] or { }")
    put(p + "fuzz_comma_after_tag.yaml", "\n!o,", "run", 2, "2:3: error: YAML syntax error: a ',' outside [ ] or { }")
    put(p + "fuzz_text_after_document_end.yaml", base + "...\nname: other\n", "run", 2,
        "error: YAML syntax error: text after the end of the document")
    put(p + "alias_bomb_objects.yaml", base.replace("objects:\n", "x: &o [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\nobjects:\n"),
        "run", 2, "unknown key 'x'")


# ---- robot models ------------------------------------------------------------------------------

def models():
    p = "model/"
    with open(os.path.join(ROOT, "scenarios", "pick_cylinder.yaml")) as f:
        base = f.read()

    def with_model(name, xml, fragment):
        put(p + name + ".xml", xml, "none", 0, "")
        cases.pop()  # the model is not a case itself; the scenario that names it is
        put(p + name + ".yaml", base.replace("../models/ur5e_gripper.xml", name + ".xml"), "run", 2, fragment)

    with open(os.path.join(ROOT, "models", "ur5e_gripper.xml")) as f:
        ur5e = f.read()
    with_model("empty_mjcf", "", "robot")
    with_model("not_xml", "this is not xml", "robot")
    with_model("unclosed", ur5e[: len(ur5e) // 2], "robot")
    with_model("no_mujoco_root", "<robot name='r'><link name='a'/></robot>", "robot")
    with_model("no_tcp", ur5e.replace('name="tcp"', 'name="tool"'), "tcp")
    with_model("no_actuators", ur5e.split("<actuator>")[0] + ur5e.split("</actuator>")[1], "robot")
    with_model("attribute_typo", ur5e.replace("<joint ", "<joint kv=\"1\" ", 1), "robot")
    # Users' models (robot_files/robot_file, the checks of Scene::compile).
    compiler = '<compiler angle="radian"/>'
    with_model("newer_implicitfast", ur5e.replace(compiler, compiler + '\n  <option integrator="implicitfast"/>'),
               "integrator=\"implicitfast\" of <option> is newer than MuJoCo 2.2; use integrator=\"implicit\"")
    with_model("newer_position_kv", ur5e.replace('<motor name="wrist_3" joint="wrist_3_joint" class="ur5e" ctrlrange="-28 28"/>',
                                                 '<position name="wrist_3" joint="wrist_3_joint" kp="100" kv="10"/>'),
               "attribute 'kv' of <position> is newer than MuJoCo 2.2")
    with_model("newer_frame", ur5e.replace("<worldbody>", "<worldbody>\n    <frame pos=\"0 0 0\"/>"),
               "<frame> is not an element of MuJoCo 2.2")
    with_model("include_missing", ur5e.replace(compiler, compiler + '\n  <include file="no_such_part.xml"/>'),
               "no_such_part.xml: error: not a regular file")
    with_model("include_self", ur5e.replace(compiler, compiler + '\n  <include file="include_self.xml"/>'),
               "include_self.xml' includes itself")
    with_model("servo_without_forcerange",
               ur5e.replace('<motor name="wrist_3" joint="wrist_3_joint" class="ur5e" ctrlrange="-28 28"/>',
                            '<position name="wrist_3" joint="wrist_3_joint" kp="100"/>'),
               "actuator 'wrist_3' is a servo (position or velocity), not a torque motor, and has no forcerange")
    with_model("motor_without_limit",
               ur5e.replace('<motor name="wrist_3" joint="wrist_3_joint" class="ur5e" ctrlrange="-28 28"/>',
                            '<motor name="wrist_3" joint="wrist_3_joint" ctrllimited="false"/>'),
               "actuator 'wrist_3' has no torque limit")
    with_model("arm_joint_slide", ur5e.replace('<joint name="elbow_joint" range="-3.141593 3.141593"/>',
                                               '<joint name="elbow_joint" type="slide" range="-0.1 0.1"/>'),
               "joint 'elbow_joint' is not a hinge")
    with_model("arm_actuator_on_tendon",
               ur5e.replace('<motor name="elbow" joint="elbow_joint" class="ur5e" ctrlrange="-150 150"/>',
                            '<motor name="elbow" tendon="gripper_width" class="ur5e" ctrlrange="-150 150"/>'),
               "actuator 'elbow' does not drive joint 'elbow_joint' directly")
    with_model("mesh_file_missing", ur5e.replace("<worldbody>", '<asset><mesh name="m" file="no_such_mesh.obj"/></asset>\n  <worldbody>'),
               "no_such_mesh.obj")
    # A URDF is converted; the bundled one has no gripper, so the gripper's names are missing.
    with open(os.path.join(ROOT, "models", "ur5e.urdf")) as f:
        with_model("urdf_without_gripper", f.read(), "has no joint named 'finger_left_joint'")
    with open(os.path.join(ROOT, "tests", "fixtures", "lint", "zero_effort.urdf")) as f:
        with_model("urdf_lint_error", f.read().replace("package://ur5e_yframes/", "../../../../models/ur5e_yframes/"),
                   ":60: error: joint 'joint_4' has a zero or missing effort")
    put(p + "names_missing.yaml",
        base.replace("  home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]   # rad, shoulder_pan .. wrist_3",
                     "  home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]\n"
                     "  names: {joints: [a, b, c, d, e, f], tcp: {body: nobody, offset: [0, 0, 0.1]}}")
            .replace("../models/ur5e_gripper.xml", "../../../../models/ur5e_gripper.xml"),
        "run", 2, "has no joint named 'f' ('robot.names.joints[5]')")
    with_model("doctype_bomb", "<?xml version='1.0'?><!DOCTYPE m [<!ENTITY a 'aaaaaaaaaa'>"
               "<!ENTITY b '&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;'><!ENTITY c '&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;'>"
               "<!ENTITY d '&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;'>]><mujoco model='&d;'/>", "robot")


# ---- recordings (graspsim replay) ---------------------------------------------------------------

REC_MAGIC = b"GSREC\r\n\x1a"


def zstd_raw_frame(raw):
    """A zstd frame of raw (stored) blocks: valid zstd without a compressor (RFC 8878)."""
    out = struct.pack("<I", 0xFD2FB528) + bytes([0xE0]) + struct.pack("<Q", len(raw))  # single segment, 8-byte size
    chunks = [raw[i:i + 65536] for i in range(0, len(raw), 65536)] or [b""]
    for i, chunk in enumerate(chunks):
        last = 1 if i == len(chunks) - 1 else 0
        header = last | (0 << 1) | (len(chunk) << 3)
        out += struct.pack("<I", header)[:3] + chunk
    return out


def rec_file(header=None, records=b"", version=1, raw_size=None, body=None):
    if header is None:
        header = '{"nq":2,"nv":2,"nu":1,"seed":1,"scenario":"none.yaml"}'
    head = REC_MAGIC + struct.pack("<II", version, len(header)) + header.encode()
    if body is None:
        frame = zstd_raw_frame(records)
        body = struct.pack("<II", len(records) if raw_size is None else raw_size, len(frame)) + frame
    return head + body


def rec_step(step=1, nq=2, nv=2, nu=1):
    return b"S" + struct.pack("<qd", step, step * 1e-3) + bytes(8 * (nq + nv + nu)) + bytes(14 * 2)


def rec_event(text):
    return b"E" + struct.pack("<I", len(text)) + text.encode()


def recordings():
    p = "recording/"
    hdr = '{"nq":2,"nv":2,"nu":1,"seed":1,"scenario":"none.yaml"}'
    hstart = 16 + len(hdr)  # where the first block starts
    put(p + "empty.rec", "", "replay", 2, "at byte 0: truncated: the file header needs 16 bytes")
    put(p + "text.rec", "this is not a recording, it is text\n", "replay", 2, "not a graspsim recording (bad magic)")
    put(p + "png.rec", b"\x89PNG\r\n\x1a\n" + bytes(32), "replay", 2, "bad magic")
    put(p + "magic_only.rec", REC_MAGIC, "replay", 2, "at byte 0: truncated")
    put(p + "version_0.rec", rec_file(version=0), "replay", 2, "format version 0 is not a version")
    put(p + "version_2.rec", rec_file(version=2), "replay", 2, "format version 2 is newer than this graspsim reads (1)")
    put(p + "version_huge.rec", rec_file(version=0xFFFFFFFF), "replay", 2, "format version 4294967295 is newer")
    put(p + "header_huge.rec", REC_MAGIC + struct.pack("<II", 1, 0xFFFFFFFF), "replay", 2,
        "a header of 4294967295 bytes is beyond the 16777216 allowed")
    put(p + "header_cut.rec", REC_MAGIC + struct.pack("<II", 1, 400) + b'{"nq":', "replay", 2,
        "at byte 16: truncated: the JSON header needs 400 bytes, 6 are left")
    for name, header, msg in [
            ("header_not_json", "{nq: 2", "the header is not JSON"),
            ("header_array", "[1,2,3]", "'nq' is missing"),
            ("header_no_nq", '{"nv":2,"nu":1}', "'nq' is missing"),
            ("header_nq_negative", '{"nq":-1,"nv":2,"nu":1}', "'nq' is missing or not a count"),
            ("header_nq_float", '{"nq":2.5,"nv":2,"nu":1}', "'nq' is missing or not a count"),
            ("header_nq_string", '{"nq":"2","nv":2,"nu":1}', "'nq' is missing or not a count"),
            ("header_nq_huge", '{"nq":99999999999,"nv":2,"nu":1}', "'nq' is missing or not a count in [0, 1048576]"),
            ("header_nv_missing", '{"nq":2,"nu":1}', "'nv' is missing"),
            ("header_nu_null", '{"nq":2,"nv":2,"nu":null}', "'nu' is missing")]:
        put(p + name + ".rec", rec_file(header=header), "replay", 2, msg)
    good = rec_step() + rec_event('{"type":"end"}')
    # Block sizes: declared beyond the limit, beyond zstd's bound, zero; a cut block.
    put(p + "block_raw_huge.rec", rec_file(records=good, raw_size=0xFFFFFFFF), "replay", 2,
        f"at byte {hstart}: a block declares 4294967295 bytes")
    put(p + "block_raw_zero.rec", rec_file(body=struct.pack("<II", 0, 10) + bytes(10)), "replay", 2,
        "a block declares 0 bytes")
    put(p + "block_compressed_huge.rec", rec_file(body=struct.pack("<II", 100, 0x7FFFFFFF)), "replay", 2,
        "beyond what a block can hold")
    put(p + "block_sizes_cut.rec", rec_file(body=struct.pack("<I", 100)), "replay", 2,
        f"at byte {hstart}: truncated: a block's sizes needs 8 bytes, 4 are left")
    frame = zstd_raw_frame(good)
    put(p + "block_cut.rec", rec_file(body=struct.pack("<II", len(good), len(frame)) + frame[:-5]), "replay", 2,
        f"at byte {hstart + 8}: truncated: a block needs {len(frame)} bytes")
    put(p + "block_garbage.rec", rec_file(body=struct.pack("<II", 64, 32) + bytes(range(32))), "replay", 2,
        f"at byte {hstart}: a corrupt block: zstd:")
    put(p + "block_raw_mismatch.rec", rec_file(records=good, raw_size=len(good) + 7), "replay", 2,
        "a corrupt block")
    bad_magic_frame = bytearray(frame)
    bad_magic_frame[0] ^= 0xFF
    put(p + "block_bad_zstd_magic.rec", rec_file(body=struct.pack("<II", len(good), len(frame)) + bytes(bad_magic_frame)),
        "replay", 2, "a corrupt block: zstd: Unknown frame descriptor")
    # Records inside a valid block.
    put(p + "record_unknown_kind.rec", rec_file(records=b"X" + good), "replay", 2, "an unknown record kind at byte 0")
    put(p + "record_step_cut.rec", rec_file(records=rec_step()[:30]), "replay", 2, "a record is cut short")
    put(p + "record_event_cut.rec", rec_file(records=b"E" + struct.pack("<I", 1000) + b"{}"), "replay", 2,
        f"at byte {hstart}: a record is cut short at byte 5 of the block")
    put(p + "record_event_not_json.rec", rec_file(records=rec_event("{type: end")), "replay", 2,
        "the event at byte 1 of the block is not an event")
    put(p + "record_event_no_type.rec", rec_file(records=rec_event('{"t": 1}')), "replay", 2, "is not an event: no type")
    put(p + "record_event_type_number.rec", rec_file(records=rec_event('{"type": 5}')), "replay", 2, "no type")
    put(p + "record_after_end.rec", rec_file(records=good + rec_step(2)), "replay", 2, "a record after the end record")
    put(p + "data_after_end.rec", rec_file(records=good) + rec_file(records=good)[hstart:], "replay", 2,
        "data after the end record")
    put(p + "step_dims_bigger.rec", rec_file(records=rec_step(nq=3) + rec_event('{"type":"end"}')), "replay", 2,
        "an unknown record kind at byte 85")  # a step of another layout: what is left is no record
    # Well-formed but without what a replay needs.
    put(p + "no_states.rec", rec_file(records=rec_event('{"type":"end"}')), "replay", 2, "none.yaml")
    put(p + "no_scenario.rec", rec_file(header='{"nq":2,"nv":2,"nu":1,"seed":1}', records=good), "replay", 2,
        "the recording names no scenario")
    put(p + "scenario_missing.rec", rec_file(records=good), "replay", 2, "none.yaml")
    # Not a case: a well-formed recording of several steps and events, a seed for
    # fuzz/recording_fuzz (tools/fuzz seeds from this folder).
    seed = b"".join(rec_step(i) for i in range(1, 40)) + rec_event('{"type":"stage_begin","t":0.0,"stage":"a"}') \
        + rec_event('{"type":"stage_end","t":0.04,"stage":"a","t0":0.0,"ok":true,"comment":""}') \
        + rec_event('{"type":"end"}')
    with open(os.path.join(OUT, p, "fuzz_seed_valid.rec"), "wb") as f:
        f.write(rec_file(records=seed))


# ---- mesh objects ------------------------------------------------------------------------------

def data(name, content):
    """A file a case refers to, not a case itself."""
    path = os.path.join(OUT, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(content if isinstance(content, bytes) else content.encode())


def meshes():
    p = "mesh/"
    with open(os.path.join(ROOT, "scenarios", "pick_bottle.yaml")) as f:
        base = f.read().replace("../models/", "../../../../models/")
    mesh_line = "mesh: ../../../../models/objects/bottle.obj"
    assert mesh_line in base

    def bad_mesh(name, file_name, content, fragment):
        """A scenario whose bottle is `file_name` (written with `content` unless None)."""
        if content is not None:
            data(p + file_name, content)
        put(p + name + ".yaml", base.replace(mesh_line, "mesh: " + file_name), "run", 2, fragment)

    def edit(name, old, new, fragment):
        assert old in base, old
        put(p + name + ".yaml", base.replace(old, new), "run", 2, fragment)

    tetra = "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.1\n"
    faces = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    bad_mesh("empty_obj", "empty.obj", "", "is empty")
    bad_mesh("vertices_only", "vertices_only.obj", tetra, "has no triangles")
    bad_mesh("nan_vertex", "nan_vertex.obj", tetra.replace("0.05 0 0", "nan 0 0") + faces, "is not finite")
    bad_mesh("flat", "flat.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0.1 0.1 0\nf 1 2 3\nf 2 4 3\n", "is flat")
    bad_mesh("text_as_stl", "text.stl", "solid x\nnot an STL at all\n", "has no triangles")
    bad_mesh("text_as_glb", "text.glb", '{"asset": "no"}', "cannot be read")
    bad_mesh("binary_garbage", "garbage.dae", bytes(range(256)) * 8, "cannot be read")
    bad_mesh("unknown_format", "points.xyz123", "1 2 3\n4 5 6\n", "cannot be read")
    stl_header = b"graspsim corpus".ljust(80, b" ")
    bad_mesh("stl_truncated", "truncated.stl", stl_header + struct.pack("<I", 1000) + bytes(50 * 2), "mesh file")
    bad_mesh("stl_count_wraps", "count_wraps.stl", stl_header + struct.pack("<I", 0xFFFFFFFF) + bytes(50), "mesh file")
    bad_mesh("face_index_out_of_range", "bad_index.obj", tetra + "f 1 2 99\n", "mesh file")
    bad_mesh("ply_face_out_of_range", "bad_face.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
             "mesh file")
    bad_mesh("missing", "no_such_mesh.obj", None, "does not exist")
    bad_mesh("directory", "a_folder.obj", None, "is not a regular file")
    os.makedirs(os.path.join(OUT, p, "a_folder.obj"), exist_ok=True)
    data(p + "a_folder.obj/.keep", "")
    bad_mesh("device", "/dev/zero", None, "is not a regular file")
    data(p + "tetra.obj", tetra + faces)  # a valid part for the collision cases
    edit("mm_units", "scale: {uniform: [0.9, 1.05]}", "scale: 1000", "'objects[0].scale' must be in (0, 100]")
    edit("too_large", "scale: {uniform: [0.9, 1.05]}", "scale: 20", "every extent must be in [0.002, 2]")
    edit("scale_zero", "scale: {uniform: [0.9, 1.05]}", "scale: 0", "'objects[0].scale' must be in (0, 100]")
    edit("mass_and_density", "mass: {uniform: [0.3, 0.6]}", "mass: 0.3\n    density: 1000", "exactly one of them, got both")
    edit("neither_mass_nor_density", "    mass: {uniform: [0.3, 0.6]}          # kg (a part-filled bottle)\n", "",
         "exactly one of them, got neither")
    edit("density_huge", "mass: {uniform: [0.3, 0.6]}", "density: 1e7", "'objects[0].density' must be in [1, 50000]")
    put(p + "density_heavy.yaml", base.replace("mass: {uniform: [0.3, 0.6]}", "density: 49000").replace(
        "scale: {uniform: [0.9, 1.05]}", "scale: 4"), "run", 2, "'objects[0].density' gives a mass of")
    edit("collision_not_list", "    mass:", "    collision: tetra.obj\n    mass:", "must be a list of 1 to 64 mesh files")
    edit("collision_empty", "    mass:", "    collision: []\n    mass:", "must be a list of 1 to 64 mesh files")
    edit("collision_missing", "    mass:", "    collision: [tetra.obj, nothing.stl]\n    mass:",
         "'objects[0].collision[1]': file")
    edit("collision_bad_part", "    mass:", "    collision: [tetra.obj, empty.obj]\n    mass:",
         "'objects[0].collision[1]': mesh file")
    edit("radius_on_mesh", "    mass:", "    radius: 0.03\n    mass:", "'objects[0].radius' is not for shape mesh")
    edit("mesh_on_cylinder", "shape: mesh", "shape: cylinder\n    radius: 0.03\n    height: 0.1",
         "'objects[0].mesh' is only valid for shape mesh")
    edit("shape_unknown", "shape: mesh", "shape: torus", "must be one of: cylinder, box, mesh")


if __name__ == "__main__":
    if os.path.isdir(OUT):
        shutil.rmtree(OUT)
    os.makedirs(OUT)
    pcd()
    ply()
    scenarios()
    models()
    recordings()
    meshes()
    with open(os.path.join(HERE, "cases.tsv"), "w") as f:
        f.write("# file\tcommand\texit code\tfragment of the output (written by make_corpus.py)\n")
        for name, command, code, fragment in cases:
            f.write(f"{name}\t{command}\t{code}\t{fragment}\n")
    print(f"{len(cases)} cases in {OUT}")
