#!/usr/bin/env python3
"""Converts a glref JSON scene (../shared/tools/glref/README.md) into the equivalent .glint
scene, so glint and the OpenGL reference render the same thing.

    scripts/glref_to_glint.py SCENE.json [--shading MODE] > SCENE.glint

Mode names map as the glref README says: glref flat/gouraud = glint flat/gouraud, glref phong
(GLSL, half vector) = glint blinn_phong, glref phong-r (reflection vector) = glint phong.
"""
import argparse
import json
import re
import sys

SHADING = {"flat": "flat", "gouraud": "gouraud", "phong": "blinn_phong", "phong-r": "phong"}


def load(path):
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"(^|[^:\"])//[^\n]*", r"\1", text)
    return json.loads(text)


def num(x):
    return repr(float(x)).rstrip("0").rstrip(".") if isinstance(x, float) else str(x)


def vec(v):
    if isinstance(v, (int, float)):
        v = [v, v, v]
    return "[" + " ".join(num(x) for x in v) + "]"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("--shading", choices=sorted(SHADING))
    a = ap.parse_args()
    s = load(a.scene)
    out = ["glint 1", f"// converted from {a.scene.split('/')[-1]} by scripts/glref_to_glint.py"]
    if "comment" in s:
        out.append("// " + s["comment"])
    img = f"image {{ size {s.get('width', 640)} {s.get('height', 480)}"
    if "background" in s:
        img += f"  background {vec(s['background'])}"
    out.append(img + " }")
    c = s.get("camera", {})
    cam = ["camera {"]
    if c.get("type", "perspective") == "orthographic":
        cam.append(f"projection orthographic  height {num(c.get('height', 2))}")
    else:
        cam.append(f"fov {num(c.get('fovy', 45))}deg")
    cam.append(f"position {vec(c.get('eye', [0, 0, 5]))}  look_at {vec(c.get('target', [0, 0, 0]))}"
               f"  up {vec(c.get('up', [0, 1, 0]))}")
    cam.append(f"near {num(c.get('near', 0.1))}  far {num(c.get('far', 100))} }}")
    out.append(" ".join(cam))
    if "ambient" in s:
        out.append(f"ambient {vec(s['ambient'])}")
    flags = []
    for key in ("two_sided", "local_viewer", "clamp"):
        if key in s:
            flags.append(f"{key} {'on' if s[key] else 'off'}")
    if flags:
        out.append("lighting { " + "  ".join(flags) + " }")
    for i, l in enumerate(s.get("lights", [])):
        t = l.get("type", "point")
        body = []
        if t in ("point", "spot"):
            body.append(f"position {vec(l.get('position', [0, 0, 0]))}")
        if t == "directional":
            body.append(f"direction {vec(l.get('direction', [0, 0, -1]))}")
        if t == "spot":
            body.append(f"direction {vec(l.get('spot_direction', [0, 0, -1]))}")
            body.append(f"cutoff {num(l.get('spot_cutoff', 45))}deg")
            body.append(f"exponent {num(l.get('spot_exponent', 0))}")
        for key in ("ambient", "diffuse", "specular"):
            if key in l:
                body.append(f"{key} {vec(l[key])}")
        if "attenuation" in l and t != "directional":
            body.append(f"attenuation {vec(l['attenuation'])}")
        out.append(f"light l{i} {t} {{ " + "  ".join(body) + " }")
    for i, o in enumerate(s.get("objects", [])):
        prim = o.get("primitive", "icosphere")
        subdiv = o.get("subdiv", 3 if prim == "icosphere" else 1)
        body = [f"{prim} {subdiv}"]
        if "translate" in o:
            body.append(f"translate {vec(o['translate'])}")
        if "rotate" in o:
            r = o["rotate"]
            body.append(f"rotate {num(r.get('angle', 0))}deg {vec(r.get('axis', [0, 1, 0]))}")
        if "scale" in o:
            body.append(f"scale {vec(o['scale'])}")
        m = o.get("material")
        if m is not None:
            mb = [f"{k} {vec(m[k])}" for k in ("ambient", "diffuse", "specular", "emission") if k in m]
            if "shininess" in m:
                mb.append(f"shininess {num(m['shininess'])}")
            body.append("material { " + "  ".join(mb) + " }")
        else:
            body.append("material { }")
        body.append(f"shading {SHADING[a.shading or o.get('shading', 'gouraud')]}")
        if s.get("cull_backfaces"):
            body.append("cull back")
        out.append(f"object o{i} {{\n  " + "\n  ".join(body) + "\n}")
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
