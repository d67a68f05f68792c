#!/usr/bin/env python3
"""Writes the bundled window designs data/designs/*.svg (deterministic; Python 3 standard library only).

    python3 data/designs/make_designs.py            # write every design
    python3 data/designs/make_designs.py --check    # verify the files are what the script writes

Each design keeps its window's outer outline exactly as core/windows.cpp generates it for the lancet
or rose parameters the window had (the interior meshes cut their openings at that outline:
data/meshes/make_interiors.py reads the parameters back from the root's data-frame-* attributes), and
draws inside it, in painter's order (a later shape covers the earlier ones, docs/scenes.md):

- lancets: one light per column (the stone mullions of the interior mesh stand on the column lines);
  each light has a border of alternating stripes, a fillet, a mosaic ground (diamonds of one glass on a
  net of another) and stacked medallions (circles, quatrefoils, lozenges) with a ring, a ground of
  their own and a figure of irregular cut pieces (mound, robe in two or three pieces, halo, head);
- roses: the cells between the tracery rings and radial bars alternate two grounds, each holds a
  medallion, the centre a larger one.

Every shape names its glass (data-glass, from data/glass/); its fill is that glass's colour for an
editor. Neighbouring pieces always differ in glass (tests/core/test_svg_design.cpp checks it): the
colour rules are noted where the pieces are drawn. What each window is based on is in README.md.
"""
import argparse
import array
import math
import os
import random
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SQRT3 = math.sqrt(3.0)

# Display colours (for editors only; vitrail reads data-glass).
# Display colours for an editor: each glass's transmitted colour under D65 (core/svg_design.h
# glass_srgb_d65, the fills `vitrail window export` writes). vitrail itself reads data-glass.
FILL = {
    "cobalt-blue": "#0043fa", "copper-ruby": "#790000", "pot-metal-amber": "#ffd200",
    "silver-stain-yellow": "#fbeb42", "chromium-green": "#9de03e", "iron-green-antique": "#eef5e7",
    "manganese-purple": "#ad009f", "clear-float": "#f4f5f5",
}
B, R, AM, Y, G, GA, P, W = ("cobalt-blue", "copper-ruby", "pot-metal-amber", "silver-stain-yellow",
                            "chromium-green", "iron-green-antique", "manganese-purple", "clear-float")

# ---------------------------------------------------------------------------------------------
# Styles: which glass goes where. Rules that keep neighbours apart:
#   stripes (two, alternating) touch the fillet; the fillet touches stripes, net and tiles;
#   the net and tiles touch each other, the fillet and medallion rings; a ring touches the net, tiles,
#   its medallion's ground and mound; the figure's pieces avoid the medallion ground, mound, halo, head.
STYLES = {
    # Chartres, west lancets (c. 1145-55): the 12th-century blue (blue diamonds in a thin red lattice),
    # red and blue borders, "white" (iron-green) fillets, pot-metal yellow rings. data/scenes/README.md's
    # dating: no silver stain (from c. 1300), no chromium green (19th c.), no modern clear float.
    "chartres-12c": dict(glasses=(B, R, AM, GA, P), stripes=(R, B), fillet=GA, net=R, tiles=B, lattice=True, rings=(AM, AM),
                         grounds=(B, R), mound=GA, halo=AM, head=GA, shapes=("circle", "lozenge")),
    # Chartres, 13th-century medallion windows: red grounds in the medallions, a blue and red mosaic.
    "chartres-13c": dict(glasses=(B, R, AM, GA, P), stripes=(B, R), fillet=GA, net=B, tiles=R, rings=(AM, AM),
                         grounds=(R, R), mound=GA, halo=AM, head=GA, shapes=("quatrefoil", "circle", "lozenge")),
    # Sainte-Chapelle (1242-48): stacked quatrefoils and circles on a red and blue mosaic, narrow
    # borders; deep blue and red, pot-metal yellow, purple, green-white (no silver stain, chromium green
    # or clear float).
    "sainte-chapelle": dict(glasses=(B, R, AM, GA, P), stripes=(B, R), fillet=GA, net=B, tiles=R, rings=(AM, AM),
                            grounds=(B, R), mound=GA, halo=AM, head=GA, shapes=("quatrefoil", "circle")),
    # St. Vitus: Gothic revival of the 1860s-1930s (the nave was finished 1873-1929): figure medallions
    # with yellow and green rings on a blue and purple mosaic, red and amber borders.
    "st-vitus": dict(glasses=(B, R, AM, Y, G, GA, P, W), stripes=(R, AM), fillet=W, net=B, tiles=P, rings=(Y, G),
                     grounds=(R, B), mound=GA, halo=Y, head=W, shapes=("circle", "quatrefoil"), stain=True),
    # Mucha's window (1931): the yellows and greens it is famous for.
    "mucha": dict(glasses=(B, R, AM, Y, G, GA, P, W), stripes=(G, B), fillet=W, net=GA, tiles=Y, rings=(B, R),
                  grounds=(AM, G), mound=GA, halo=W, head=Y, shapes=("circle", "circle", "quatrefoil"), stain=True),
}

# The windows: (scene, name, layout, parameters, style). Outline parameters are the ones the scenes had
# with their generators (keep them: the interiors cut their openings there).
WINDOWS = [
    ("st-vitus", "west-rose", "rose", dict(radius=5.0, petals=12, rings=3), "st-vitus"),
    ("st-vitus", "south-transept", "lancet", dict(width=7.0, height=14.0, rows=6, columns=4), "st-vitus"),
    ("st-vitus", "mucha", "lancet", dict(width=3.2, height=10.0, rows=5, columns=2), "mucha"),
    ("st-vitus", "nave-south-1", "lancet", dict(width=3.2, height=9.0), "st-vitus"),
    ("st-vitus", "nave-south-2", "lancet", dict(width=3.2, height=9.0), "st-vitus"),
    ("st-vitus", "nave-south-3", "lancet", dict(width=2.6, height=9.0), "st-vitus"),
    ("st-vitus", "ambulatory-south", "lancet", dict(width=3.0, height=10.0), "st-vitus"),
    ("st-vitus", "clerestory-south-1", "lancet", dict(width=3.5, height=15.0, rows=6, columns=2), "st-vitus"),
    ("st-vitus", "clerestory-south-2", "lancet", dict(width=3.5, height=15.0, rows=6, columns=2), "st-vitus"),
    ("st-vitus", "choir-axis", "lancet", dict(width=2.8, height=15.0, rows=6, columns=2), "st-vitus"),
    ("chartres", "west-rose", "rose", dict(radius=6.0, petals=12, rings=3), "chartres-13c"),
    ("chartres", "west-lancet-north", "lancet", dict(width=3.0, height=10.0, rows=6, columns=2), "chartres-12c"),
    ("chartres", "west-lancet-centre", "lancet", dict(width=3.0, height=10.0, rows=6, columns=2), "chartres-12c"),
    ("chartres", "west-lancet-south", "lancet", dict(width=3.0, height=10.0, rows=6, columns=2), "chartres-12c"),
    ("chartres", "north-rose", "rose", dict(radius=5.25, petals=12, rings=3), "chartres-13c"),
    ("chartres", "south-rose", "rose", dict(radius=5.25, petals=12, rings=3), "chartres-13c"),
    ("chartres", "nave-south-1", "lancet", dict(width=2.6, height=9.0), "chartres-13c"),
    ("chartres", "nave-south-2", "lancet", dict(width=2.6, height=9.0), "chartres-13c"),
    ("chartres", "nave-south-3", "lancet", dict(width=2.6, height=9.0), "chartres-13c"),
    ("chartres", "belle-verriere", "lancet", dict(width=2.6, height=10.0, rows=6, columns=2), "chartres-12c"),
    ("chartres", "choir-axis", "lancet", dict(width=2.6, height=16.0, rows=6, columns=2), "chartres-13c"),
    ("sainte-chapelle", "west-rose", "rose", dict(radius=4.5, petals=16, rings=2), "sainte-chapelle"),
] + [("sainte-chapelle", n, "lancet", dict(width=4.4, height=15.35, rows=6, columns=4), "sainte-chapelle")
     for n in ("bay-south-1", "bay-south-2", "bay-south-3", "bay-south-4", "bay-north-2", "bay-north-3")] + [
    ("sainte-chapelle", n, "lancet", dict(width=2.1, height=13.45, rows=6, columns=1), "sainte-chapelle")
    for n in ("apse-south", "apse-axis", "apse-north")]


def file_name(scene, name):
    return "%s-%s.svg" % (scene, name)


def paint_file_name(scene, name):
    return "%s-%s-paint.png" % (scene, name)


# ---------------------------------------------------------------------------------------------
# Paint layers (core/paint.h, docs/model.md "Painted detail"): a PNG over the design's viewBox, seen
# from inside as the SVG is (column 0 at u = +W/2, row 0 at v = +H/2), drawn as the paint looks on a
# light table: grey 1 - c (c the grisaille coverage: 1 a trace line, 0.1-0.4 a matt wash) and the
# silver stain s as yellowness (blue channel (1 - c)(1 - s)).

PAINT_TEXELS = 1.0e6          # at most about this many texels a layer
PAINT_TEXEL_MIN = 0.004       # metres: no finer than 4 mm
MATTE_BASE = 0.03             # a thin wash over all the glass (density 0.09)
MATTE_LEAD = 0.22             # matting at the lead line, fading over MATTE_WIDTH (back-painting against the lead)
MATTE_WIDTH = 0.035


class Paint:
    def __init__(self, width, height):
        self.W, self.H = width, height
        self.texel = max(PAINT_TEXEL_MIN, math.sqrt(width * height / PAINT_TEXELS))
        self.nx = max(1, int(math.ceil(width / self.texel)))
        self.ny = max(1, int(math.ceil(height / self.texel)))
        self.c = array.array("f", [MATTE_BASE]) * (self.nx * self.ny)
        self.s = array.array("f", [0.0]) * (self.nx * self.ny)

    def _px(self, u, v):
        return ((self.W / 2 - u) / self.W * self.nx - 0.5, (self.H / 2 - v) / self.H * self.ny - 0.5)

    def _centre(self, i, j):
        return (self.W / 2 - (i + 0.5) * self.W / self.nx, self.H / 2 - (j + 0.5) * self.H / self.ny)

    def _box(self, u0, v0, u1, v1):
        x0, y1 = self._px(u1, v0)
        x1, y0 = self._px(u0, v1)
        return (max(0, int(math.floor(x0))), min(self.nx - 1, int(math.ceil(x1))),
                max(0, int(math.floor(y0))), min(self.ny - 1, int(math.ceil(y1))))

    def _segment(self, a, b, reach, value_at, layer):
        """Sets layer[k] = max(layer[k], value_at(d)) for the texels within `reach` of segment a-b."""
        i0, i1, j0, j1 = self._box(min(a[0], b[0]) - reach, min(a[1], b[1]) - reach,
                                   max(a[0], b[0]) + reach, max(a[1], b[1]) + reach)
        ax, ay = a
        dx, dy = b[0] - ax, b[1] - ay
        L2 = dx * dx + dy * dy
        su, sv = self.W / self.nx, self.H / self.ny
        for j in range(j0, j1 + 1):
            v = self.H / 2 - (j + 0.5) * sv
            row = j * self.nx
            for i in range(i0, i1 + 1):
                u = self.W / 2 - (i + 0.5) * su
                if L2 > 0:
                    t = ((u - ax) * dx + (v - ay) * dy) / L2
                    t = 0.0 if t < 0 else 1.0 if t > 1 else t
                else:
                    t = 0.0
                ex, ey = u - ax - t * dx, v - ay - t * dy
                d = math.sqrt(ex * ex + ey * ey)
                if d < reach:
                    val = value_at(d)
                    if val > layer[row + i]:
                        layer[row + i] = val

    def trace(self, pts, width, value=1.0, closed=False):
        """A trace line of `width` metres through pts, anti-aliased over one texel."""
        half, tx = width / 2, self.texel
        f = lambda d: value * min(1.0, max(0.0, (half - d) / tx + 0.5))
        n = len(pts)
        for k in range(n if closed else n - 1):
            self._segment(pts[k], pts[(k + 1) % n], half + tx, f, self.c)

    def matte_line(self, pts, width, value, closed=False):
        """A soft matt wash: `value` on the line, falling to 0 at `width` from it."""
        f = lambda d: value * (1 - d / width) ** 2
        n = len(pts)
        for k in range(n if closed else n - 1):
            self._segment(pts[k], pts[(k + 1) % n], width, f, self.c)

    def stain_disk(self, cu, cv, r, value, above=None):
        """Silver stain over a disk (only above v = `above` when given), edge softened over one texel."""
        i0, i1, j0, j1 = self._box(cu - r, cv - r, cu + r, cv + r)
        for j in range(j0, j1 + 1):
            for i in range(i0, i1 + 1):
                u, v = self._centre(i, j)
                if above is not None and v < above:
                    continue
                d = math.hypot(u - cu, v - cv)
                val = value * min(1.0, max(0.0, (r - d) / self.texel + 0.5))
                k = j * self.nx + i
                if val > self.s[k]:
                    self.s[k] = val

    def png(self):
        """8-bit grey, or RGB where some texel is stained."""
        rgb = any(v > 0 for v in self.s)
        raw = bytearray()
        for j in range(self.ny):
            raw.append(0)
            for i in range(self.nx):
                k = j * self.nx + i
                t = 1.0 - min(1.0, max(0.0, self.c[k]))
                g = int(round(255 * t))
                if rgb:
                    st = min(1.0, max(0.0, self.s[k]))
                    raw += bytes((g, g, int(round(255 * t * (1 - st)))))
                else:
                    raw.append(g)

        def chunk(tag, data):
            return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff)
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.nx, self.ny, 8, 2 if rgb else 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def arc_pts(cu, cv, r, a0, a1, n=10):
    return [(cu + r * math.cos(a0 + (a1 - a0) * k / n), cv + r * math.sin(a0 + (a1 - a0) * k / n)) for k in range(n + 1)]


def quad_pts(p0, p1, p2, n=10):
    return [((1 - t) ** 2 * p0[0] + 2 * (1 - t) * t * p1[0] + t * t * p2[0],
             (1 - t) ** 2 * p0[1] + 2 * (1 - t) * t * p1[1] + t * t * p2[1]) for t in (k / n for k in range(n + 1))]


def paint_face(paint, hu, hv, rh, stain_hair):
    """Head-and-halo trace lines in the 12th-13th c. manner: brows, almond eyes with pupils, the nose
    line, mouth, chin, hair locks; silver stain on the hair (St. Vitus only)."""
    w = max(0.004, 0.07 * rh)
    for sx in (-1, 1):
        ex, ey = hu + sx * 0.36 * rh, hv + 0.12 * rh
        paint.trace(arc_pts(ex, ey + 0.02 * rh, 0.22 * rh, math.radians(30), math.radians(150)), w)          # brow
        paint.trace(quad_pts((ex - 0.16 * rh, ey), (ex, ey + 0.09 * rh), (ex + 0.16 * rh, ey)), 0.8 * w)   # upper lid
        paint.trace(quad_pts((ex - 0.16 * rh, ey), (ex, ey - 0.07 * rh), (ex + 0.16 * rh, ey)), 0.6 * w)   # lower lid
        paint.trace([(ex, ey - 0.01 * rh), (ex, ey + 0.03 * rh)], 1.6 * w)                                  # pupil
        paint.matte_line([(ex - 0.1 * rh, ey - 0.1 * rh), (ex + 0.1 * rh, ey - 0.1 * rh)], 0.12 * rh, 0.3)  # shadow under the eye
    paint.trace(quad_pts((hu + 0.05 * rh, hv + 0.12 * rh), (hu - 0.02 * rh, hv - 0.1 * rh), (hu + 0.1 * rh, hv - 0.28 * rh)), w)
    paint.trace(quad_pts((hu - 0.2 * rh, hv - 0.48 * rh), (hu, hv - 0.53 * rh), (hu + 0.2 * rh, hv - 0.48 * rh)), w)  # mouth
    paint.trace(arc_pts(hu, hv - 0.25 * rh, 0.55 * rh, math.radians(235), math.radians(305)), 0.7 * w)     # chin
    paint.matte_line(arc_pts(hu, hv, 0.9 * rh, math.radians(200), math.radians(340)), 0.25 * rh, 0.25)    # modelling of the jaw
    for k in range(5):                                                                                      # locks of hair
        a = math.radians(25 + 130 * k / 4)
        paint.trace(arc_pts(hu + 0.25 * rh * math.cos(a), hv + 0.25 * rh * math.sin(a), 0.6 * rh, a - 0.5, a + 0.35, 6), 0.8 * w)
    if stain_hair:
        paint.stain_disk(hu, hv, 0.98 * rh, 0.85, above=hv + 0.3 * rh)


def paint_halo(paint, hu, hv, r_inner, r_outer, stain):
    """The halo: a trace ring inside its lead, a ring of pearls; silver stain on white glass."""
    w = max(0.004, 0.05 * r_outer)
    paint.trace(circle_pts(hu, hv, 0.9 * r_outer + 0.1 * r_inner, 40), w, closed=True)
    for k in range(16):
        a = 2 * math.pi * k / 16
        rr = 0.5 * (r_inner + r_outer)
        x, y = hu + rr * math.cos(a), hv + rr * math.sin(a)
        if y > hv - 0.2 * r_outer:   # the pearls show above the shoulders
            paint.trace([(x, y), (x + 1e-4, y)], 1.5 * w)
    if stain:
        paint.stain_disk(hu, hv, r_outer, 0.9)


def paint_robe(paint, rng, robe):
    """Drapery: fold lines from the shoulders fanning to the hem, each with a matt shadow beside it."""
    (bl, br, tr, tl) = robe
    n = rng.choice((3, 4, 5))
    w = max(0.004, 0.012 * math.hypot(tr[0] - tl[0], tr[1] - tl[1]) / 0.2)
    for k in range(n):
        t = (k + 0.5) / n
        top = (tl[0] + (tr[0] - tl[0]) * (0.2 + 0.6 * t), tl[1] + (tr[1] - tl[1]) * t - 0.03)
        bot = (bl[0] + (br[0] - bl[0]) * t + rng.uniform(-0.02, 0.02), bl[1] + 0.02)
        mid = ((top[0] + bot[0]) / 2 + rng.uniform(-0.04, 0.04), (top[1] + bot[1]) / 2)
        pts = quad_pts(top, mid, bot, 12)
        paint.trace(pts, w)
        paint.matte_line([(x + 0.012, y) for x, y in pts], 0.03, 0.35)
    # the hem
    paint.trace(quad_pts((bl[0] + 0.01, bl[1] + 0.04), ((bl[0] + br[0]) / 2, bl[1] + 0.015), (br[0] - 0.01, br[1] + 0.04)), 0.8 * w)


def paint_foliage(paint, light, border):
    """Border foliage: a stem along the border's middle with leaves on alternate sides, back-matted."""
    stem = inset(light, border / 2)
    if len(stem) < 3:
        return
    paint.matte_line(stem, border * 0.45, 0.18, closed=True)
    paint.trace(stem, max(0.004, 0.05 * border), closed=True)
    n = len(stem)
    side = 1
    step = max(0.1, 1.2 * border)
    for k in range(n):
        p, q = stem[k], stem[(k + 1) % n]
        L = math.hypot(q[0] - p[0], q[1] - p[1])
        if L < 1e-9:
            continue
        tu, tv = (q[0] - p[0]) / L, (q[1] - p[1]) / L
        nu, nv = -tv, tu
        m = int(L // step)
        for j in range(m):
            t = (j + 0.5) * step
            x, y = p[0] + tu * t, p[1] + tv * t
            tip = (x + (0.3 * tu + side * 0.35 * nu) * border, y + (0.3 * tv + side * 0.35 * nv) * border)
            ctl = (x + (0.05 * tu + side * 0.3 * nu) * border, y + (0.05 * tv + side * 0.3 * nv) * border)
            ctl2 = (x + (0.35 * tu + side * 0.1 * nu) * border, y + (0.35 * tv + side * 0.1 * nv) * border)
            paint.trace(quad_pts((x, y), ctl, tip, 6) + quad_pts(tip, ctl2, (x, y), 6)[1:], max(0.004, 0.04 * border))
            side = -side


# ---------------------------------------------------------------------------------------------
# Geometry in the window's (u, v) metres (u to the right seen from OUTSIDE, v up); the SVG is the
# window seen from inside: x = -u, y = -v, in millimetres.

def clip(poly, a, b, c):
    """The part of polygon `poly` where a u + b v <= c (Sutherland-Hodgman, one half-plane)."""
    out = []
    n = len(poly)
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        fp, fq = a * p[0] + b * p[1] - c, a * q[0] + b * q[1] - c
        if fp <= 0:
            out.append(p)
        if (fp < 0 < fq) or (fq < 0 < fp):
            t = fp / (fp - fq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def clip_convex(poly, convex):
    """poly ∩ convex (counter-clockwise)."""
    n = len(convex)
    for i in range(n):
        p, q = convex[i], convex[(i + 1) % n]
        # inside is to the left of p->q: -(q-p) x (r-p) <= 0
        a, b = (q[1] - p[1]), -(q[0] - p[0])
        poly = clip(poly, a, b, a * p[0] + b * p[1])
        if len(poly) < 3:
            return []
    return poly


def area(poly):
    return 0.5 * sum(poly[i][0] * poly[(i + 1) % len(poly)][1] - poly[(i + 1) % len(poly)][0] * poly[i][1]
                     for i in range(len(poly)))


def inset(convex, d):
    """A convex polygon moved inward by d on every edge."""
    out = convex
    n = len(convex)
    for i in range(n):
        p, q = convex[i], convex[(i + 1) % n]
        L = math.hypot(q[0] - p[0], q[1] - p[1])
        if L < 1e-12:
            continue
        a, b = (q[1] - p[1]) / L, -(q[0] - p[0]) / L
        out = clip(out, a, b, a * p[0] + b * p[1] - d)
        if len(out) < 3:
            return []
    return out


def arch_height(arch, w):
    return {"pointed": w * SQRT3 / 2, "round": w / 2, "flat": 0.0}[arch]


def lancet_outline(w, h, columns, arch="pointed"):
    """Counter-clockwise; the same vertices as core/windows.cpp generate_lancet's union."""
    spring = h / 2 - arch_height(arch, w)

    def top(u):
        c = -w / 2 if u >= 0 else w / 2
        return spring + math.sqrt(max(0.0, w * w - (u - c) * (u - c)))
    pts = [(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, spring)]
    for c in reversed(range(columns)):
        u0, u1 = -w / 2 + w * c / columns, -w / 2 + w * (c + 1) / columns
        steps = max(2, int(math.ceil((u1 - u0) / w * 180.0 / math.pi * 3 / 5.0)))
        for k in range(steps + 1):
            u = u1 + (u0 - u1) * k / steps
            p = (u, top(u))
            if abs(p[0] - pts[-1][0]) > 1e-12 or abs(p[1] - pts[-1][1]) > 1e-12:
                pts.append(p)
    if abs(pts[-1][0] - pts[0][0]) < 1e-12 and abs(pts[-1][1] - pts[0][1]) < 1e-12:
        pts.pop()
    return pts


def circle_pts(cx, cy, r, n=48, phase=0.0):
    return [(cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n)) for k in range(n)]


class Svg:
    def __init__(self, title, width, height, frame):
        self.title, self.w, self.h, self.frame = title, width, height, frame
        self.items = []
        self.count = 0
        self.outlines = []   # (u, v) polygons of the pieces, for the matting toward the leads
        self.paint_ops = []  # callables drawing on a Paint, in order

    def _attrs(self, glass, pid):
        self.count += 1
        return 'id="%s" data-glass="%s" fill="%s"' % (pid, glass, FILL[glass])

    def polygon(self, pid, glass, pts):
        if len(pts) < 3 or abs(area(pts)) < 2e-6:
            return
        self.items.append('<polygon %s points="%s"/>' % (self._attrs(glass, pid), " ".join(
            "%s,%s" % (mm(-u), mm(-v)) for u, v in pts)))
        self.outlines.append(list(pts))

    def circle(self, pid, glass, cu, cv, r):
        self.items.append('<circle %s cx="%s" cy="%s" r="%s"/>' % (self._attrs(glass, pid), mm(-cu), mm(-cv), mm(r)))
        self.outlines.append(circle_pts(cu, cv, r, 32))

    def path(self, pid, glass, d):
        self.items.append('<path %s d="%s"/>' % (self._attrs(glass, pid), d))

    def group(self, label):
        self.items.append("<!-- %s -->" % label)

    def text(self):
        W, H = self.w * 1000, self.h * 1000
        frame = " ".join('data-frame-%s="%s"' % (k, v) for k, v in self.frame.items())
        head = ('<?xml version="1.0" encoding="UTF-8"?>\n'
                "<!-- Written by data/designs/make_designs.py; do not edit by hand (see data/designs/README.md). -->\n"
                '<svg xmlns="http://www.w3.org/2000/svg" width="%smm" height="%smm" viewBox="%s %s %s %s" %s>\n'
                "  <title>%s</title>\n"
                '  <g stroke="#1b1b1b" stroke-width="8" stroke-linejoin="round">\n'
                % (mm(W / 1000), mm(H / 1000), mm(-W / 2000), mm(-H / 2000), mm(W / 1000), mm(H / 1000), frame, self.title))
        return head + "".join("    %s\n" % i for i in self.items) + "  </g>\n</svg>\n"

    def paint(self):
        """The paint layer: matting toward every lead line, then the trace and stain in drawing order."""
        p = Paint(self.w, self.h)
        for poly in self.outlines:
            p.matte_line(poly, MATTE_WIDTH, MATTE_LEAD, closed=True)
        for op in self.paint_ops:
            op(p)
        return p


def mm(metres):
    s = "%.3f" % (metres * 1000)
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def arc_path(points_and_arcs):
    """SVG path data from [(u, v) start, (r, large, sweep, (u, v)) ...] in window metres."""
    (u0, v0), rest = points_and_arcs[0], points_and_arcs[1:]
    d = ["M%s %s" % (mm(-u0), mm(-v0))]
    for r, large, sweep, (u, v) in rest:
        d.append("A%s %s 0 %d %d %s %s" % (mm(r), mm(r), large, sweep, mm(-u), mm(-v)))
    return " ".join(d) + " Z"


def quatrefoil_path(cu, cv, rr, d):
    """Four lobes of radius rr centred d from (cu, cv) on the axes, as arcs between the outer cusps."""
    t = (d + math.sqrt(2 * rr * rr - d * d)) / 2   # cusp at (t, t) for the lobes on +u and +v
    cusps = [(cu + t * sx, cv + t * sy) for sx, sy in ((1, -1), (1, 1), (-1, 1), (-1, -1))]
    lobes = [(cu + d, cv), (cu, cv + d), (cu - d, cv), (cu, cv - d)]
    parts = [cusps[0]]
    for k in range(4):
        c, p, q = lobes[k], cusps[k], cusps[(k + 1) % 4]
        # The arc goes around the far side of its lobe (through c + rr · outward): more than half a turn
        # when the cusps lie behind the lobe's centre.
        a0 = math.atan2(p[1] - c[1], p[0] - c[0])
        a1 = math.atan2(q[1] - c[1], q[0] - c[0])
        span = (a1 - a0) % (2 * math.pi)          # counter-clockwise in (u, v) from p to q
        large = 1 if span > math.pi else 0
        # (x, y) = (-u, -v) is a half turn, so the arc still runs with increasing angle in the SVG's
        # own frame: sweep-flag 1.
        parts.append((rr, large, 1, q))
    return arc_path(parts)


def quatrefoil_radius(rr, d):
    """Distance from the centre to a cusp: the largest circle inside the quatrefoil is about this."""
    t = (d + math.sqrt(2 * rr * rr - d * d)) / 2
    return t * math.sqrt(2)


# ---------------------------------------------------------------------------------------------
# Medallions

def medallion(svg, rng, pid, cu, cv, ro, shape, ring, ground, st):
    """A medallion of outer size ro centred at (cu, cv): ring, ground, figure. Returns nothing."""
    rw = max(0.045, 0.1 * ro)  # ring width
    if shape == "circle":
        svg.circle(pid + "-ring", ring, cu, cv, ro)
        svg.circle(pid + "-ground", ground, cu, cv, ro - rw)
        inner = ro - rw
    elif shape == "quatrefoil":
        d = 0.42 * ro
        rr = ro - d
        svg.path(pid + "-ring", ring, quatrefoil_path(cu, cv, rr, d))
        svg.path(pid + "-ground", ground, quatrefoil_path(cu, cv, rr - rw, d))
        inner = quatrefoil_radius(rr - rw, d) * 0.98
    else:  # lozenge
        svg.polygon(pid + "-ring", ring, [(cu, cv - ro), (cu + ro * 0.8, cv), (cu, cv + ro), (cu - ro * 0.8, cv)])
        k = (ro - rw * 1.4) / ro
        svg.polygon(pid + "-ground", ground, [(cu, cv - ro * k), (cu + ro * 0.8 * k, cv), (cu, cv + ro * k), (cu - ro * 0.8 * k, cv)])
        inner = (ro - rw * 1.4) * 0.62
    figure(svg, rng, pid, cu, cv, inner, ground, st)


def figure(svg, rng, pid, cu, cv, r, ground, st):
    """A standing figure inside a circle of radius r: mound, robe (2-3 pieces), halo, head."""
    # The mound: the part of the circle (1 cm larger, reaching into the ring) below a chord.
    yb = cv - 0.62 * r
    rm = r + 0.01
    alpha = math.asin((yb - cv) / rm)
    n = 24
    mound = [(cu + rm * math.cos(math.pi - alpha + (math.pi + 2 * alpha) * k / n),
              cv + rm * math.sin(math.pi - alpha + (math.pi + 2 * alpha) * k / n)) for k in range(n + 1)]
    svg.polygon(pid + "-mound", st["mound"], mound)
    # The robe: a trapezoid from the mound to the shoulders, leaning a little, cut by one or two lines.
    lean = rng.uniform(-0.12, 0.12) * r
    bw, sw = rng.uniform(0.55, 0.75) * r, rng.uniform(0.30, 0.40) * r
    ys = cv + rng.uniform(0.22, 0.32) * r
    robe = [(cu - bw / 2, yb - 0.01 * r), (cu + bw / 2, yb - 0.01 * r), (cu + lean + sw / 2, ys), (cu + lean - sw / 2, ys)]
    pieces = [robe]
    avoid = {ground, st["mound"], st["halo"], st["head"]}
    palette = [g for g in st["glasses"] if g not in avoid]
    # Every robe piece touches the others, so they need as many glasses as pieces.
    for _ in range(min(rng.choice((1, 1, 2)), len(palette) - 1)):
        big = max(pieces, key=lambda p: abs(area(p)))
        pieces.remove(big)
        # a line through the piece's centroid, at a random slant
        mx = sum(p[0] for p in big) / len(big)
        my = sum(p[1] for p in big) / len(big)
        ang = rng.uniform(0.25, 2.9)
        a, b = math.sin(ang), -math.cos(ang)
        c = a * mx + b * my
        for part in (clip(big, a, b, c), clip(big, -a, -b, -c)):
            if len(part) >= 3 and abs(area(part)) > 1e-4:
                pieces.append(part)
    rng.shuffle(palette)
    for k, piece in enumerate(pieces):  # every robe piece touches the others: all different
        svg.polygon("%s-robe%d" % (pid, k + 1), palette[k % len(palette)], piece)
    # Halo over the robe's top and the head on it.
    hr = 0.19 * r
    hu, hv = cu + lean, ys + 0.95 * hr
    svg.circle(pid + "-halo", st["halo"], hu, hv, hr * 1.45)
    svg.circle(pid + "-head", st["head"], hu, hv, hr * 0.8)
    # Paint (its own random stream: the design's pieces do not change with it). Silver stain only in
    # the styles that postdate c. 1300 (st["stain"]): on white heads (the hair) and white halos.
    prng = random.Random(zlib.crc32(pid.encode()))
    stain = st.get("stain", False)
    svg.paint_ops.append(lambda p: paint_robe(p, prng, robe))
    svg.paint_ops.append(lambda p: paint_halo(p, hu, hv, hr * 0.8, hr * 1.45, stain and st["halo"] == W))
    svg.paint_ops.append(lambda p: paint_face(p, hu, hv, hr * 0.8, stain and st["head"] == W))


# ---------------------------------------------------------------------------------------------
# Lancets

def light_polygon(outline, u0, u1):
    return clip(clip(outline, -1, 0, -u0), 1, 0, u1)


def lancet(key, name, p, style):
    st = STYLES[style]
    w, h = p["width"], p["height"]
    columns = p.get("columns", 2)
    rows = p.get("rows", 4)
    rng = random.Random(zlib.crc32(("%s/%s" % (key, name)).encode()))
    outline = lancet_outline(w, h, columns)
    svg = Svg("%s: %s (%s style)" % (key, name, style), w, h,
              {"layout": "lancet", "width": w, "height": h, "arch": "pointed", "rows": rows, "columns": columns})
    lw = w / columns
    border = min(0.16, max(0.08, 0.09 * lw))
    fillet = 0.035
    band = 0.55
    spring = h / 2 - arch_height("pointed", w)
    for c in range(columns):
        u0, u1 = -w / 2 + lw * c, -w / 2 + lw * (c + 1)
        light = light_polygon(outline, u0, u1)
        svg.group("light %d" % (c + 1))
        # Border: horizontal stripes over the whole light, alternating (phase by light, so that the
        # stripes of neighbouring lights differ across the mullion line).
        nb = int(math.ceil(h / band)) + 40
        for k in range(nb):
            v0, v1 = -h / 2 + band * k, -h / 2 + band * (k + 1)
            stripe = clip(clip(light, 0, -1, -v0), 0, 1, v1)
            if len(stripe) >= 3:
                svg.polygon("L%d-border%02d" % (c + 1, k + 1), st["stripes"][(k + c) % 2], stripe)
        inner = inset(light, border)
        svg.paint_ops.append(lambda p, light=light, border=border: paint_foliage(p, light, border))
        svg.polygon("L%d-fillet" % (c + 1), st["fillet"], inner)
        field = inset(inner, fillet)
        # Ground: a mosaic of diamonds clipped to the field, the two ground glasses alternating by row
        # (a diamond's four neighbours lie in the rows above and below); or, with `lattice`, diamonds of
        # the tile glass shrunk inside a net of the other, so that the tiles touch only the net.
        lattice = st.get("lattice", False)
        if lattice:
            svg.polygon("L%d-net" % (c + 1), st["net"], field)
        fu0, fu1 = min(q[0] for q in field), max(q[0] for q in field)
        fv0, fv1 = min(q[1] for q in field), max(q[1] for q in field)
        fw = fu1 - fu0
        dw = fw / max(2, round(fw / 0.45))
        dh = 1.4 * dw
        t = 0
        j = 0
        while fv0 + (j - 1) * dh / 2 <= fv1:
            vc = fv0 + j * dh / 2
            i = 0
            while fu0 + (i - 1) * dw <= fu1:
                uc = fu0 + i * dw + (dw / 2 if j % 2 else 0)
                k = 0.84 if lattice else 1.0
                tile = [(uc, vc - k * dh / 2), (uc + k * dw / 2, vc), (uc, vc + k * dh / 2), (uc - k * dw / 2, vc)]
                tile = clip_convex(tile, field)
                if len(tile) >= 3 and abs(area(tile)) > 1e-6:
                    t += 1
                    svg.polygon("L%d-tile%03d" % (c + 1, t), st["tiles"] if lattice else (st["net"], st["tiles"])[j % 2], tile)
                i += 1
            j += 1
        # Medallions stacked in the straight part, centred; one more in the light's head if it fits.
        ro = min(0.44 * fw, 0.62)
        gap = 0.5 * ro + 0.15
        straight = spring - (fv0 + 0.05)
        n = max(1, int((straight + gap) // (2 * ro + gap)))
        pitch = (straight - 2 * ro * n) / (n + 1)
        uc = (fu0 + fu1) / 2
        shapes = st["shapes"]
        top_medallion = fv0 + 0.05
        for m in range(n):
            vc = fv0 + 0.05 + pitch * (m + 1) + ro * (2 * m + 1)
            shape = shapes[(m + c) % len(shapes)]
            top_medallion = vc + ro
            medallion(svg, rng, "L%d-m%d" % (c + 1, m + 1), uc, vc, ro, shape, st["rings"][(m + c) % 2],
                      st["grounds"][(m + c + 1) % 2], st)
        # Head: the biggest circle that fits the field above the springing line, if any.
        head = [q for q in field if q[1] > spring]
        if head:
            top = max(q[1] for q in field)
            rh = 0.0
            for cand in [spring + x * 0.05 for x in range(1, 60)]:
                if cand >= top:
                    break
                # the field's half width at height cand, and the distance to the top
                row = clip(clip(field, 0, -1, -(cand - 1e-6)), 0, 1, cand + 1e-6)
                if len(row) < 3:
                    break
                half = (max(q[0] for q in row) - min(q[0] for q in row)) / 2
                r = min(half * 0.78, (top - cand) * 0.5, ro, cand - top_medallion - 0.08)
                if r > rh:
                    rh, best = r, cand
            if rh > 0.15:
                cu = (min(q[0] for q in field) + max(q[0] for q in field)) / 2
                row = clip(clip(field, 0, -1, -(best - 1e-6)), 0, 1, best + 1e-6)
                cu = (max(q[0] for q in row) + min(q[0] for q in row)) / 2
                svg.circle("L%d-oculus-ring" % (c + 1), st["rings"][c % 2], cu, best, rh)
                rosette(svg, rng, "L%d-oculus" % (c + 1), cu, best, rh - max(0.045, 0.1 * rh), st["rings"][c % 2], st)
    return svg


def rosette(svg, rng, pid, cu, cv, r, ring, st):
    """A flower of wedge petals around a centre boss, inside a circle of radius r."""
    n = rng.choice((6, 8))
    a0 = rng.uniform(0, math.pi / n)
    colours = [g for g in st["glasses"] if g not in (ring, W, GA)] or [g for g in st["glasses"] if g != ring]
    if len(colours) < 3:
        colours = [g for g in st["glasses"] if g != ring]
    rng.shuffle(colours)
    c1, c2 = colours[0], colours[1]      # petals alternate (n even)
    boss = colours[2]
    for k in range(n):
        a, b = a0 + 2 * math.pi * k / n, a0 + 2 * math.pi * (k + 1) / n
        pts = [(cu, cv)] + [(cu + r * math.cos(a + (b - a) * s / 6), cv + r * math.sin(a + (b - a) * s / 6)) for s in range(7)]
        svg.polygon("%s-petal%d" % (pid, k + 1), c1 if k % 2 == 0 else c2, pts)
        mid = (a + b) / 2
        vein = [(cu + 0.35 * r * math.cos(mid), cv + 0.35 * r * math.sin(mid)), (cu + 0.85 * r * math.cos(mid), cv + 0.85 * r * math.sin(mid))]
        svg.paint_ops.append(lambda p, vein=vein: p.trace(vein, max(0.004, 0.03 * r)))
    svg.circle(pid + "-boss", boss, cu, cv, 0.3 * r)
    svg.paint_ops.append(lambda p: p.trace(circle_pts(cu, cv, 0.2 * r, 24), max(0.004, 0.025 * r), closed=True))


# ---------------------------------------------------------------------------------------------
# Roses

def rose(key, name, p, style):
    st = STYLES[style]
    R_, petals, rings = p["radius"], p["petals"], p["rings"]
    cr = p.get("center_radius", R_ / 4)
    rng = random.Random(zlib.crc32(("%s/%s" % (key, name)).encode()))
    svg = Svg("%s: %s (%s style)" % (key, name, style), 2 * R_, 2 * R_,
              {"layout": "rose", "radius": R_, "petals": petals, "rings": rings, "center-radius": cr})
    sector = 360.0 / petals
    steps = max(1, int(math.ceil(sector / 5.0)))

    def at(r, deg):
        a = math.radians(deg)
        return (r * math.cos(a), r * math.sin(a))
    # Cells exactly as core/windows.cpp generate_rose (the outer ring's outer arc is the outline).
    grounds = (st["net"], st["tiles"])
    for k in range(rings):
        r0 = cr + (R_ - cr) * k / rings
        r1 = cr + (R_ - cr) * (k + 1) / rings
        svg.group("ring %d" % (k + 1))
        for s in range(petals):
            a0, a1 = 90.0 - sector * s, 90.0 - sector * (s + 1)
            cell = [at(r1, a0 + (a1 - a0) * j / steps) for j in range(steps + 1)]
            cell += [at(r0, a0 + (a1 - a0) * j / steps) for j in range(steps, -1, -1)]
            svg.polygon("ring%d-%02d" % (k + 1, s + 1), grounds[(k + s) % 2], cell)
        # A medallion in every cell, clear of the tracery bars (0.10 m) by 5 cm.
        rm = (r0 + r1) / 2
        half_arc = rm * math.sin(math.radians(sector / 2)) - 0.10
        ro = min((r1 - r0) / 2 - 0.10, half_arc)
        for s in range(petals):
            a = 90.0 - sector * (s + 0.5)
            cu, cv = at(rm, a)
            shape = ("circle", "quatrefoil", "lozenge")[k % 3] if style != "sainte-chapelle" else ("quatrefoil", "circle")[k % 2]
            if ro < 0.3:
                svg.circle("ring%d-%02d-m-ring" % (k + 1, s + 1), st["rings"][k % 2], cu, cv, ro)
                rosette(svg, rng, "ring%d-%02d-m" % (k + 1, s + 1), cu, cv, ro - max(0.045, 0.1 * ro), st["rings"][k % 2], st)
            else:
                medallion(svg, rng, "ring%d-%02d-m" % (k + 1, s + 1), cu, cv, ro, shape, st["rings"][k % 2],
                          st["grounds"][(k + s) % 2], st)
    # The centre: a polygon of 4 petals sides (as the generator) in a ring glass, and a medallion.
    centre = [at(cr, 90.0 - 360.0 * j / (4 * petals)) for j in range(4 * petals)]
    svg.group("centre")
    svg.polygon("center", st["fillet"], centre)
    medallion(svg, rng, "center-m", 0.0, 0.0, cr - 0.12, "circle", st["rings"][0], st["grounds"][0], st)
    return svg


def build(entry):
    key, name, layout, p, style = entry
    return (rose if layout == "rose" else lancet)(key, name, p, style)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="verify the files instead of writing them")
    a = ap.parse_args()
    bad = 0
    total = 0
    for entry in WINDOWS:
        svg = build(entry)
        text = svg.text()
        path = os.path.join(HERE, file_name(entry[0], entry[1]))
        total += svg.count
        png = svg.paint().png()
        paint_path = os.path.join(HERE, paint_file_name(entry[0], entry[1]))
        if a.check:
            with open(path) as f:
                if f.read() != text:
                    print("PROBLEM %s differs from what the script writes (rerun it)" % os.path.basename(path))
                    bad += 1
            with open(paint_path, "rb") as f:
                if f.read() != png:
                    print("PROBLEM %s differs from what the script writes (rerun it)" % os.path.basename(paint_path))
                    bad += 1
        else:
            with open(path + ".tmp", "w") as f:
                f.write(text)
            os.replace(path + ".tmp", path)
            with open(paint_path + ".tmp", "wb") as f:
                f.write(png)
            os.replace(paint_path + ".tmp", paint_path)
        print("%-40s %4d shapes" % (os.path.basename(path), svg.count))
    print("%d designs, %d shapes%s" % (len(WINDOWS), total, "; check: " + ("OK" if not bad else "%d problem(s)" % bad) if a.check else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
