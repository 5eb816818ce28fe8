#!/usr/bin/env python3
"""Writes the generated part of the malformed-input corpus, tests/malformed/gen_*.glint.

Deterministic: the same files, byte for byte, on every run (no randomness, no clock). Each
case is one hostile or broken scene; its expectation (exit code and first diagnostic line of
`glint check`) lives beside it in gen_*.expected, written by `--bless` from the built glint
and reviewed by hand before it is checked in. The hand-written cases (hand_*.glint) and the
helper files they include (files/) are not touched.

  scripts/make_malformed.py                 # (re)write tests/malformed/gen_*.glint
  scripts/make_malformed.py --bless GLINT   # also write gen_*.expected from GLINT check
"""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "malformed")

HEAD = "glint 1\n"
# A scene that checks clean; cases break one thing in it.
BASE = (HEAD + "image { size 64 48 }\n"
        "camera { position [0 0 5]  look_at [0 0 0]  fov 45deg }\n"
        "light key point { position [2 2 2] }\n")


def obj(body, name="o"):
    return BASE + "object %s { %s }\n" % (name, body)


def cases():
    c = {}
    # --- lexical -----------------------------------------------------------------------
    for ch in "@#%^&*!~`;:,.|?<>":
        c["lex_char_%02x" % ord(ch)] = BASE + "ambient 0.2 %s\n" % ch
    for n in ["1.2.3", "2e", "1e999", "-", "+", "1e-99999", "0x10", "1..2", "--1"]:
        c["lex_number_%s" % n.replace(".", "d").replace("-", "m").replace("+", "p")] = (
            BASE + "ambient %s\n" % n)
    for unit in ["km", "degs", "rad2", "Deg", "grad"]:
        c["lex_unit_%s" % unit] = BASE + "camera2 { fov 45%s }\n" % unit
    c["lex_unterminated_string"] = BASE + 'output { file "a.png }\n'
    c["lex_unterminated_comment"] = BASE + "/* never closed\nambient 0.2\n"
    for esc in "aqx0u'":
        c["lex_escape_%02x" % ord(esc)] = BASE + 'output { file "a\\%s.png" }\n' % esc
    c["lex_nul"] = BASE + "ambient 0.2\x00\n"
    c["lex_bom_twice"] = "\ufeff\ufeff" + BASE
    c["lex_nonascii_key"] = BASE + "ambiént 0.2\n"
    c["lex_nonascii_value"] = BASE + "ambient \u00b5\n"
    # --- control characters --------------------------------------------------------------
    for b in [0x01, 0x07, 0x08, 0x0b, 0x0c, 0x1b, 0x7f]:
        c["ctl_source_%02x" % b] = BASE + "ambient 0.2 %s\n" % chr(b)
        c["ctl_string_%02x" % b] = BASE + 'output { file "a%s[31mb.png" }\n' % chr(b)
    c["ctl_cr_alone"] = BASE.replace("\n", "\r") + "ambient @\n"
    # --- invalid UTF-8 (written as bytes) --------------------------------------------------
    c["utf8_ff"] = (BASE + "ambient 0.2 ").encode() + b"\xff\n"
    c["utf8_stray_continuation"] = (BASE + "ambient ").encode() + b"\x80\n"
    c["utf8_overlong_2"] = (BASE + "ambient ").encode() + b"\xc0\xaf\n"
    c["utf8_overlong_3"] = (BASE + "ambient ").encode() + b"\xe0\x80\xaf\n"
    c["utf8_surrogate"] = (BASE + "ambient ").encode() + b"\xed\xa0\x80\n"
    c["utf8_above_max"] = (BASE + "ambient ").encode() + b"\xf4\x90\x80\x80\n"
    c["utf8_truncated"] = (BASE + "ambient ").encode() + b"\xe2\x82\n"
    c["utf8_in_string_ff"] = (BASE + 'output { file "a').encode() + b"\xff" + b'.png" }\n'
    c["utf8_in_string_surrogate"] = (BASE + 'output { file "a').encode() + b"\xed\xb0\x80" + \
        b'.png" }\n'
    c["utf8_in_string_overlong"] = (BASE + 'output { file "a').encode() + b"\xe0\x80\xaf" + \
        b'.png" }\n'
    c["utf8_c1_in_string"] = BASE + 'material m { diffuse "\u009b31m" }\n'
    c["utf8_bidi_in_string"] = BASE + 'material m { diffuse "\u202eabc" }\n'
    # --- structural ------------------------------------------------------------------------
    c["struct_empty"] = ""
    c["struct_only_comment"] = "// nothing\n"
    c["struct_no_version"] = "image { size 64 48 }\n"
    c["struct_version_2"] = "glint 2\n"
    c["struct_version_float"] = "glint 1.5\n"
    c["struct_version_string"] = 'glint "1"\n'
    c["struct_unclosed_block"] = BASE + "object o { icosphere 1\n"
    c["struct_unmatched_brace"] = BASE + "}\n"
    c["struct_unclosed_vector"] = BASE + "ambient [0.2 0.2\n"
    c["struct_nested_blocks"] = BASE + "object o { " * 40 + "}" * 40 + "\n"
    c["struct_nested_vectors"] = BASE + "ambient " + "[" * 100 + "]" * 100 + "\n"
    c["struct_deep_brackets"] = BASE + "ambient " + "[" * 100000 + "\n"
    c["struct_unknown_top"] = BASE + "objekt o { icosphere 1 }\n"
    c["struct_unknown_key"] = obj("icosfere 1")
    c["struct_duplicate_image"] = BASE + "image { size 8 8 }\n"
    c["struct_duplicate_key"] = BASE + "material m { diffuse 1 diffuse 1 }\n"
    c["struct_duplicate_object"] = obj("icosphere 1") + "object o { cube 1 }\n"
    c["struct_duplicate_light"] = BASE + "light key point { position [1 1 1] }\n"
    c["struct_two_geometries"] = obj("icosphere 1 cube 1")
    c["struct_no_geometry"] = obj("translate [0 0 0]")
    c["struct_value_without_key"] = BASE + "[1 2 3]\n"
    c["struct_number_at_top"] = BASE + "42\n"
    c["struct_equals_stray"] = BASE + "= 3\n"
    c["struct_include_no_string"] = BASE + "include materials\n"
    c["struct_include_two_values"] = BASE + 'include "a.glint" "b.glint"\n'
    c["struct_include_in_block"] = obj('include "x.glint" icosphere 1')
    c["struct_param_no_equals"] = BASE + "param a 3\n"
    c["struct_param_two_values"] = BASE + "param a = 1 2\n"
    c["struct_light_no_type"] = HEAD + "light l { position [1 1 1] }\n"
    c["struct_light_bad_type"] = HEAD + "light l area { position [1 1 1] }\n"
    c["struct_object_no_name"] = HEAD + "object { icosphere 1 }\n"
    c["struct_garbage"] = "\x89PNG\r\n\x1a\n"
    # --- types -----------------------------------------------------------------------------
    c["type_size_string"] = HEAD + 'image { size "64 48" }\n'
    c["type_size_one"] = HEAD + "image { size 64 }\n"
    c["type_size_float"] = HEAD + "image { size 64.5 48 }\n"
    c["type_samples_vector"] = HEAD + "image { samples [4] }\n"
    c["type_fov_plain"] = HEAD + "camera { fov 45 }\n"
    c["type_fov_vector"] = HEAD + "camera { fov [45deg] }\n"
    c["type_position_2"] = HEAD + "camera { position [0 0] }\n"
    c["type_position_4"] = HEAD + "camera { position [0 0 0 1] }\n"
    c["type_position_ident"] = HEAD + "camera { position origin }\n"
    c["type_position_string"] = HEAD + 'camera { position "0 0 0" }\n'
    c["type_ambient_string"] = HEAD + 'ambient "grey"\n'
    c["type_ambient_angle"] = HEAD + "ambient 0.2deg\n"
    c["type_diffuse_2"] = BASE + "material m { diffuse [1 0] }\n"
    c["type_diffuse_nested"] = BASE + "material m { diffuse [[1 0 0]] }\n"
    c["type_shininess_vector"] = BASE + "material m { shininess [1 2] }\n"
    c["type_icosphere_float"] = obj("icosphere 1.5")
    c["type_icosphere_string"] = obj('icosphere "3"')
    c["type_plane_vector"] = obj("plane [2]")
    c["type_uv_sphere_one"] = obj("uv_sphere 8")
    c["type_torus_three"] = obj("torus [8 8 1]")
    c["type_shading_number"] = obj("icosphere 1 shading 3")
    c["type_shading_unknown"] = obj("icosphere 1 shading fong")
    c["type_material_number"] = obj("icosphere 1 material 3")
    c["type_translate_2"] = obj("icosphere 1 translate [1 2]")
    c["type_rotate_plain"] = obj("icosphere 1 rotate [0 1 0 45]")
    c["type_scale_string"] = obj('icosphere 1 scale "2"')
    c["type_matrix_short"] = obj("icosphere 1 matrix [1 0 0 0]")
    c["type_mesh_indices_float"] = obj("mesh { positions [[0 0 0] [1 0 0] [0 1 0]] "
                                       "indices [0 1 2.5] }")
    c["type_mesh_positions_flat"] = obj("mesh { positions [0 0 0 1 0 0 0 1 0] indices [0 1 2] }")
    c["type_output_file_number"] = BASE + "output { file 3 }\n"
    c["type_bit_depth_string"] = BASE + 'output { file "a.png" bit_depth "8" }\n'
    c["type_light_position_ident"] = HEAD + "light l point { position up }\n"
    c["type_heightfield_height_number"] = obj("heightfield { height 3 subdiv 4 }")
    c["type_heightfield_subdiv_float"] = obj('heightfield { height "x" subdiv 4.5 }')
    c["type_param_undefined"] = BASE + "ambient $grey\n"
    c["type_param_type"] = BASE + 'param g = "x"\nambient $g\n'
    c["type_set_in_vector_string"] = HEAD + 'camera { position [0 "a" 0] }\n'
    # --- ranges ----------------------------------------------------------------------------
    for k, v in [("size 0 48", "size_zero"), ("size 16385 8", "size_big"),
                 ("size -1 8", "size_negative"), ("samples 3", "samples_3"),
                 ("samples 0", "samples_0"), ("samples 64", "samples_64"),
                 ("background [-1 0 0]", "background_negative"),
                 ("size 16384 16384 samples 16", "frame_samples")]:
        c["range_image_" + v] = HEAD + "image { %s }\n" % k
    for k, v in [("fov 0deg", "fov_0"), ("fov 180deg", "fov_180"), ("fov -10deg", "fov_neg"),
                 ("near 0", "near_0"), ("near -1", "near_neg"), ("near 1e-50", "near_tiny"),
                 ("near 1e-39", "near_denormal"), ("far 1e39", "far_huge"),
                 ("near 10 far 1", "near_far"), ("position [0 0 1e39]", "position_huge"),
                 ("position [0 0 0] look_at [0 0 0]", "look_at_self"),
                 ("fov 1e-50deg", "fov_tiny")]:
        c["range_camera_" + v] = HEAD + "camera { %s }\n" % k
    for k, v in [("shininess -1", "shininess_neg"), ("shininess 129", "shininess_big"),
                 ("diffuse [2 0 0]", "diffuse_big"), ("diffuse -0.1", "diffuse_neg"),
                 ("ambient [0 0 1e39]", "ambient_huge"), ("specular [0 0 nan]", "specular_nan"),
                 ("opacity 2", "opacity_big")]:
        c["range_material_" + v] = BASE + "material m { %s }\n" % k
    for k, v in [("icosphere -1", "ico_neg"), ("icosphere 9", "ico_9"),
                 ("plane 0", "plane_0"), ("plane 4097", "plane_big"),
                 ("cube 4096", "cube_budget"), ("cylinder 2", "cylinder_2"),
                 ("cylinder 65537", "cylinder_big"), ("cone 1", "cone_1"),
                 ("uv_sphere [2 2]", "uv_2"), ("uv_sphere [65536 65536]", "uv_budget"),
                 ("torus [8 8 -1 0.2]", "torus_neg"), ("torus [8 8 1 0]", "torus_zero"),
                 ("torus [8 8 1 1e-50]", "torus_tiny"), ("icosphere 1 scale 0", "scale_0"),
                 ("icosphere 1 scale [1 0 1]", "scale_axis_0"),
                 ("icosphere 1 scale 1e39", "scale_huge"),
                 ("heightfield { height \"x\" subdiv 0 }", "hf_subdiv_0"),
                 ("heightfield { height \"x\" subdiv 4097 }", "hf_subdiv_big"),
                 ("heightfield { height \"log(x)\" subdiv 4 }", "hf_nan"),
                 ("heightfield { height \"1/x\" subdiv 4 }", "hf_inf"),
                 ("heightfield { height \"exp(1000)\" subdiv 4 }", "hf_overflow"),
                 ("mesh { positions [[0 0 0] [1 0 0] [0 1 0]] indices [0 1 3] }",
                  "mesh_index_out"),
                 ("mesh { positions [[0 0 0] [1 0 0] [0 1 0]] indices [0 1] }", "mesh_indices_2"),
                 ("mesh { positions [[0 0 0] [1 0 0] [0 1 0]] indices [0 1 -1] }", "mesh_neg"),
                 ("mesh { positions [[0 0 0] [1 0 0] [0 1 0]] normals [[0 0 0] [0 0 1] "
                  "[0 0 1]] indices [0 1 2] }", "mesh_zero_normal"),
                 ("mesh { indices [0 1 2] }", "mesh_no_positions"),
                 ("mesh { positions [[0 0 0] [1 0 0] [0 1 0]] }", "mesh_no_indices")]:
        c["range_object_" + v] = obj(k)
    for k, v in [("position [0 0 0] attenuation [0 0 0]", "attenuation_0"),
                 ("position [0 0 0] attenuation [-1 0 0]", "attenuation_neg"),
                 ("position [0 0 1e39]", "position_huge")]:
        c["range_light_" + v] = HEAD + "light l point { %s }\n" % k
    c["range_spot_cutoff"] = HEAD + "light l spot { position [0 1 0] direction [0 -1 0] " \
        "cutoff 100deg }\n"
    c["range_directional_zero"] = HEAD + "light l directional { direction [0 0 0] }\n"
    c["range_output_empty"] = BASE + 'output { file "" }\n'
    c["range_output_ext"] = BASE + 'output { file "a.bmp" }\n'
    c["range_output_depth"] = BASE + 'output { file "a.jpg" bit_depth 16 }\n'
    c["range_output_view_only"] = BASE + 'output { file "a.png" view "sRGB" }\n'
    # --- float extremes --------------------------------------------------------------------
    for i, n in enumerate(["1e308", "-1e308", "3.5e38", "1e-320", "4.9e-324", "1e-45",
                           "0.0000000000000000000000000000000000000000000001",
                           "1" + "0" * 400, "0." + "0" * 400 + "1"]):
        c["float_near_%d" % i] = HEAD + "camera { near %s far 100 }\n" % n
        c["float_ambient_%d" % i] = HEAD + "ambient %s\n" % n
    c["float_fov_huge"] = HEAD + "camera { fov 1e308deg }\n"
    c["float_rotate_huge"] = obj("icosphere 1 rotate [0 1 0 1e300deg]")
    c["float_translate_huge"] = obj("icosphere 1 translate [3.4e38 3.4e38 3.4e38]")
    # --- huge identifiers and strings ------------------------------------------------------
    for n in [65, 1000, 100000, 1000000]:
        c["huge_key_%d" % n] = BASE + "k" * n + " 1\n"
        c["huge_name_%d" % n] = obj("icosphere 1 material " + "m" * n)
    c["huge_string"] = BASE + 'output { file "' + "a" * 200000 + '.bmp" }\n'
    c["huge_param_name"] = BASE + "ambient $" + "p" * 100000 + "\n"
    c["huge_line"] = BASE + "ambient 0.2" + " " * 200000 + "@\n"
    c["huge_many_errors"] = BASE + "@\n" * 1000
    c["huge_many_lines"] = BASE + "\n" * 200000 + "@\n"
    # --- budgets ---------------------------------------------------------------------------
    c["budget_icosphere_count"] = BASE + "".join(
        "object o%d { icosphere 8 }\n" % i for i in range(120))
    # One plane 1024 (2^21 triangles), tessellated once and instanced: the 65th is over 2^27.
    c["budget_plane_count"] = BASE + "".join(
        "object p%d { plane 1024 }\n" % i for i in range(70))
    # Instances of one mesh, then a distinct one that goes over: two tessellations in all.
    c["budget_mixed_count"] = BASE + "".join(
        "object s%d { icosphere 8 }\n" % i for i in range(100)) + "object c { cube 1024 }\n"
    c["budget_expression"] = obj('heightfield { height "%s" subdiv 4096 }' %
                                 "+".join("sin(x*%d)" % i for i in range(4000)))
    # Each heightfield is within the budget; the sixth brings the sum over it.
    c["budget_expression_sum"] = BASE + "".join(
        'object h%d { heightfield { height "%s" subdiv 512 } }\n' %
        (i, "+".join(["x*z"] * (350 + i))) for i in range(10))
    # The parameter expansion budget (`param b = [$a $a]` doubling 40 times) is the usability
    # change's (params.cpp); its cases join the corpus with it.
    # --- includes (helpers in files/) -----------------------------------------------------
    c["inc_missing"] = BASE + 'include "files/nope.glint"\n'
    c["inc_dir"] = BASE + 'include "files"\n'
    c["inc_dev_zero"] = BASE + 'include "/dev/zero"\n'
    c["inc_dev_null"] = BASE + 'include "/dev/null"\n'
    c["inc_passwd"] = BASE + 'include "/etc/passwd"\n'
    c["inc_png"] = BASE + 'include "files/not_a_scene.png"\n'
    c["inc_text"] = BASE + 'include "files/not_a_scene.txt"\n'
    c["inc_no_version"] = BASE + 'include "files/no_version.glint"\n'
    c["inc_self"] = BASE + 'include "gen_inc_self.glint"\n'
    c["inc_error_inside"] = BASE + 'include "files/broken.glint"\n'
    c["inc_deep"] = HEAD + 'include "files/deep_0.glint"\n'
    c["inc_dup_camera"] = BASE + 'include "files/camera.glint"\n'
    # --- confinement -----------------------------------------------------------------------
    for v, p in [("parent", "../x.png"), ("grandparent", "../../x.png"),
                 ("absolute", "/tmp/glint_malformed_x.png"), ("dotdot_inside", "a/../../x.png"),
                 ("etc", "/etc/glint_x.png"), ("deep_escape", "a/b/c/../../../../x.png")]:
        c["confine_" + v] = BASE + 'output { file "%s" }\n' % p
    return c


def write_inputs():
    os.makedirs(OUT, exist_ok=True)
    current = set("gen_%s" % n for n in cases())
    for name in os.listdir(OUT):
        stem, ext = os.path.splitext(name)
        # Inputs are rewritten; an expectation goes only with a case that no longer exists.
        if name.startswith("gen_") and (ext == ".glint" or stem not in current):
            os.remove(os.path.join(OUT, name))
    names = []
    for name, text in sorted(cases().items()):
        data = text if isinstance(text, bytes) else text.encode("utf-8")
        with open(os.path.join(OUT, "gen_%s.glint" % name), "wb") as f:
            f.write(data)
        names.append("gen_" + name)
    return names


def bless(glint, names):
    """Writes <case>.expected: the exit code and the first line of `glint check`'s stderr."""
    for name in sorted(n[:-6] for n in os.listdir(OUT) if n.endswith(".glint")):
        rel = os.path.join("tests", "malformed", name + ".glint")
        r = subprocess.run([glint, "check", rel], cwd=ROOT, capture_output=True,
                           stdin=subprocess.DEVNULL, env={k: v for k, v in os.environ.items()
                                                          if k != "OCIO"})
        # The repository's absolute path differs between checkouts: written as $SRC.
        first = r.stderr.split(b"\n", 1)[0].replace(os.path.realpath(ROOT).encode(), b"$SRC")
        with open(os.path.join(OUT, name + ".expected"), "wb") as f:
            f.write(b"%d\n%s\n" % (r.returncode, first))


def main():
    names = write_inputs()
    if len(sys.argv) == 3 and sys.argv[1] == "--bless":
        bless(sys.argv[2], names)
    print("%d generated cases in %s" % (len(names), OUT))


if __name__ == "__main__":
    main()
