"""The camera's numba renderer: one ray per image column through the element-id raster.

:func:`column_spans` walks the column's ray through the id raster with the one grid walk
(:mod:`hybridloc.raycast`, cell units). The ray passes over obstacles lower than the ceiling,
recording up to ``MAX_SPANS`` spans (entry / exit distance, element id, texture coordinate, face
normal), and stops at the first element as tall as the ceiling (the wall). People add spans where
the ray meets their circles. Each column is then painted back to front: ceiling and floor (by the
distance at which each pixel row meets them), the wall, then the low obstacles and people (front
face from the floor to the element's height, top surface where the camera looks down on it).
Pinhole projection with square pixels: row(z, D) = H/2 - f (z - camera height) / D, with D the
depth along the optical axis. Measured by ``hybridloc bench sim``.

The kernels are single-threaded on purpose: on the shared 2-core machine a ``parallel=True``
kernel for one image was slower than a serial one (45 ms vs 27 ms, measured at load average ~8).
:func:`column_spans` has its NumPy reference beside it; the painting has none (it is checked by
the camera tests and by byte-identical simulated datasets).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.raycast import walk_reference, walk_start, walk_step

__all__ = ["MAX_SPANS", "column_spans", "column_spans_reference", "render"]

MAX_SPANS = 12
NEAR, FAR, U, NX, NY = 0, 1, 2, 3, 4  # columns of the span table: distances (m), texture coordinate (m), normal

@nb.njit(cache=True, inline="always")
def _frac(v):
    return v - math.floor(v)


@nb.njit(cache=True, inline="always")
def _texture(tex, u, z, ca, cb, s, out):
    """RGB of texture ``tex`` at face coordinate u (m, along the face) and height z (m) into out (3,)."""
    k = 0.0  # 0 -> colour a, 1 -> colour b
    shade = 1.0
    if tex == 1:  # vertical stripes
        k = 1.0 if _frac(u / (2.0 * s)) >= 0.5 else 0.0
    elif tex == 2:  # wainscot: dark panel below 0.9 m, a rail at 0.9
        if z < 0.9:
            k = 1.0
            if _frac(u / s) < 0.04:
                shade = 0.8
        elif z < 0.96:
            k = 1.0
            shade = 0.7
    elif tex == 3:  # tiles with grout
        fu = _frac(u / s)
        fz = _frac(z / s)
        if fu < 0.06 or fz < 0.06:
            shade = 0.7
        elif (int(math.floor(u / s)) + int(math.floor(z / s))) % 2 == 1:
            k = 1.0
    elif tex == 4:  # panels / posters / windows at eye height
        fu = _frac(u / s)
        if 0.2 < fu < 0.8 and 0.9 < z < 1.9:
            k = 1.0
            if 0.45 < fu < 0.55:
                shade = 0.85
    elif tex == 5:  # wood grain
        shade = 0.86 + 0.14 * math.sin(u * 6.2831853 / s * 3.0 + 2.5 * math.sin(z * 7.0 + u * 1.3))
    elif tex == 6:  # door: frame, leaf below 2.05 m, handle
        if z < 2.05:
            fu = u / s
            if fu < 0.05 or fu > 0.95 or z > 1.98:
                shade = 0.6
                k = 1.0
            else:
                k = 1.0
                if 0.8 < fu < 0.88 and 0.95 < z < 1.05:
                    shade = 1.6
                elif z < 0.15:
                    shade = 0.75
    elif tex == 7:  # brick, running bond
        row = math.floor(z / (0.5 * s))
        off = 0.5 * s if int(row) % 2 == 1 else 0.0
        if _frac(z / (0.5 * s)) < 0.12 or _frac((u + off) / s) < 0.06:
            k = 1.0
        else:
            shade = 0.9 + 0.1 * math.sin(row * 12.9898 + math.floor((u + off) / s) * 78.233)
    for c in range(3):
        out[c] = ((1.0 - k) * ca[c] + k * cb[c]) * shade


@nb.njit(cache=True, inline="always")
def _put(img, y, c, col, lum, fog, fogc, gain):
    for ch in range(3):
        v = col[ch] * lum
        v = v * (1.0 - fog) + fogc[ch] * fog
        img[y, c, ch] = v * gain[ch]


@nb.njit(cache=True)
def column_spans(ids, gx, gy, cam_x, cam_y, dx, dy, res, t_max, el_h, el_x0, el_y0, ceil_z, spans, span_id):
    """Walk one ray through the id raster ids (Hm, Wm) from cell-unit point (gx, gy) along unit (dx, dy).

    (cam_x, cam_y) is the same point in metres, ``res`` the cell size (m), ``t_max`` the ray length
    (cells); el_h (heights, m), el_x0, el_y0 (box anchors, m) are indexed by element id. Fills spans
    (MAX_SPANS, 5) (near, far, u, nx, ny) and span_id (MAX_SPANS,) with the low elements passed and
    returns (number of spans, wall distance (m) or -1, wall id, wall u, wall nx, wall ny). A ray
    starting inside a full-height element ignores it.
    """
    Hm, Wm = ids.shape
    w = walk_start(gx, gy, dx, dy, 0.0)
    cur = 0
    if 0 <= w.ix < Wm and 0 <= w.iy < Hm:
        cur = ids[w.iy, w.ix]
    if cur > 0 and el_h[cur] >= ceil_z:
        cur = 0  # camera inside a wall: ignore it
    ns = 0
    while True:
        w, t, side = walk_step(w)
        if t > t_max or w.ix < 0 or w.ix >= Wm or w.iy < 0 or w.iy >= Hm:
            if cur > 0 and ns > 0:
                spans[ns - 1, FAR] = t * res
            return ns, -1.0, 0, 0.0, 0.0, 0.0
        nid = ids[w.iy, w.ix]
        if nid == cur:
            continue
        tm = t * res
        if cur > 0 and ns > 0:
            spans[ns - 1, FAR] = tm
        if nid > 0:
            if side == 0:
                u = (cam_y + dy * tm) - el_y0[nid]
                nx, ny = -float(w.step_x), 0.0
            else:
                u = (cam_x + dx * tm) - el_x0[nid]
                nx, ny = 0.0, -float(w.step_y)
            if el_h[nid] >= ceil_z:
                return ns, tm, nid, u, nx, ny
            if ns < MAX_SPANS:
                spans[ns, NEAR] = tm
                spans[ns, FAR] = tm + res
                spans[ns, U] = u
                spans[ns, NX] = nx
                spans[ns, NY] = ny
                span_id[ns] = nid
                ns += 1
        cur = nid


def column_spans_reference(ids, gx, gy, cam_x, cam_y, dx, dy, res, t_max, el_h, el_x0, el_y0, ceil_z):
    """NumPy reference of :func:`column_spans`: (spans (n, 5), span ids (n,), the wall tuple)."""
    Hm, Wm = ids.shape
    # every crossing up to t_max and the first one past it (no axis has a boundary gap above sqrt 2 cells)
    ts, ix, iy, side = walk_reference(gx, gy, dx, dy, 0.0, t_max + 1.5)
    on = (ix >= 0) & (ix < Wm) & (iy >= 0) & (iy < Hm)
    cell_id = np.where(on, ids[np.clip(iy, 0, Hm - 1), np.clip(ix, 0, Wm - 1)], 0)
    start = int(cell_id[0]) if on[0] else 0
    prev = np.concatenate([[0 if start > 0 and el_h[start] >= ceil_z else start], cell_id[1:-1]])
    end = 1 + int(np.argmax((ts[1:] > t_max) | ~on[1:]))  # the crossing that ends the walk
    changes = np.nonzero(cell_id[1:end] != prev[:end - 1])[0] + 1
    spans, span_ids = [], []
    for k in [*changes.tolist(), end]:
        tm = ts[k] * res
        if prev[k - 1] > 0 and spans:
            spans[-1][FAR] = tm
        if k == end:
            break
        nid = int(cell_id[k])
        if nid == 0:
            continue
        if side[k] == 0:
            u, nx, ny = (cam_y + dy * tm) - el_y0[nid], -float(1 if dx > 0 else -1), 0.0
        else:
            u, nx, ny = (cam_x + dx * tm) - el_x0[nid], 0.0, -float(1 if dy > 0 else -1)
        if el_h[nid] >= ceil_z:
            return np.array(spans).reshape(-1, 5), np.array(span_ids, np.int64), (tm, nid, u, nx, ny)
        if len(spans) < MAX_SPANS:
            spans.append([tm, tm + res, u, nx, ny])
            span_ids.append(nid)
    return np.array(spans).reshape(-1, 5), np.array(span_ids, np.int64), (-1.0, 0, 0.0, 0.0, 0.0)


@nb.njit(cache=True, inline="always")
def _people_spans(cam_x, cam_y, dx, dy, p_xy, p_r, wall_t, ns, spans, span_id):
    """Add the people (circles p_xy (P, 2), p_r (P,)) the ray meets before the wall as spans; new count."""
    for p in range(p_xy.shape[0]):
        ocx = cam_x - p_xy[p, 0]
        ocy = cam_y - p_xy[p, 1]
        cc = ocx * ocx + ocy * ocy - p_r[p] * p_r[p]
        if cc <= 0.0:
            continue
        bb = ocx * dx + ocy * dy
        disc = bb * bb - cc
        if disc <= 0.0:
            continue
        sq = math.sqrt(disc)
        t0 = -bb - sq
        if t0 <= 0.0 or (wall_t > 0 and t0 >= wall_t) or ns >= MAX_SPANS:
            continue
        hx = ocx + dx * t0
        hy = ocy + dy * t0
        spans[ns, NEAR] = t0
        spans[ns, FAR] = -bb + sq
        spans[ns, U] = math.atan2(hy, hx) * p_r[p]
        spans[ns, NX] = hx / p_r[p]
        spans[ns, NY] = hy / p_r[p]
        span_id[ns] = -(p + 1)
        ns += 1
    return ns


@nb.njit(cache=True, inline="always")
def _paint_wall(img, c, wall_t, wall_id, wall_u, wall_nx, wall_ny, cphi, f_px, cam_z, ceil_z,
                el_tex, el_ca, el_cb, el_scale, light_dir, ambient, gain, fog_m, fog_c, col):
    """The wall's rows of column c (full height); returns the rows (top, bottom) it covers (H, H: no wall)."""
    H = img.shape[0]
    half_h = 0.5 * H
    if not wall_t > 0:
        return H, H
    D = wall_t * cphi
    w_top = max(0, int(math.floor(half_h - f_px * (ceil_z - cam_z) / D)))
    w_bot = min(H, int(math.ceil(half_h + f_px * cam_z / D)))
    lum = ambient + (1.0 - ambient) * max(0.0, wall_nx * light_dir[0] + wall_ny * light_dir[1])
    fog = 1.0 - math.exp(-wall_t / fog_m)
    for y in range(w_top, w_bot):
        z = cam_z - (y + 0.5 - half_h) * D / f_px
        _texture(el_tex[wall_id], wall_u, z, el_ca[wall_id], el_cb[wall_id], el_scale[wall_id], col)
        _put(img, y, c, col, lum, fog, fog_c, gain)
    return w_top, w_bot


@nb.njit(cache=True, inline="always")
def _paint_floor_and_ceiling(img, c, w_top, w_bot, cam_x, cam_y, dx, dy, cphi, f_px, cam_z, ceil_z,
                             floor_a, floor_b, tile_m, ceil_c, light_c, light_period_m, ambient, gain, fog_m,
                             fog_c, col):
    """Rows of column c outside the wall: the ceiling above the horizon, the floor below."""
    H = img.shape[0]
    half_h = 0.5 * H
    for y in range(H):
        if w_top <= y < w_bot:
            continue
        v = y + 0.5 - half_h
        if v > 0:
            tg = f_px * cam_z / v / cphi
            px = cam_x + dx * tg
            py = cam_y + dy * tg
            tile = (int(math.floor(px / tile_m)) + int(math.floor(py / tile_m))) % 2
            grout = _frac(px / tile_m) < 0.03 or _frac(py / tile_m) < 0.03
            for ch in range(3):
                col[ch] = floor_b[ch] if tile == 1 else floor_a[ch]
            lum = (0.75 if grout else 1.0) * (ambient + (1.0 - ambient) * 0.6)
        else:
            tg = f_px * (ceil_z - cam_z) / max(-v, 1e-6) / cphi
            px = cam_x + dx * tg
            py = cam_y + dy * tg
            fu = _frac(px / light_period_m)
            fv = _frac(py / light_period_m)
            lit = 0.4 < fu < 0.6 and 0.4 < fv < 0.6
            for ch in range(3):
                col[ch] = light_c[ch] if lit else ceil_c[ch]
            lum = 1.25 if lit else ambient + (1.0 - ambient) * 0.5
        fog = 1.0 - math.exp(-tg / fog_m)
        _put(img, y, c, col, lum, fog, fog_c, gain)


@nb.njit(cache=True, inline="always")
def _paint_spans(img, c, ns, spans, span_id, cphi, f_px, cam_z, el_h, el_tex, el_ca, el_cb, el_top, el_scale,
                 p_h, p_top, p_bot, light_dir, ambient, gain, fog_m, fog_c, col):
    """The low spans of column c, far to near: front face, and the top surface where seen from above."""
    H = img.shape[0]
    half_h = 0.5 * H
    order = np.argsort(-spans[:ns, NEAR])
    for q in range(ns):
        k = order[q]
        sid = span_id[k]
        near = spans[k, NEAR]
        h = el_h[sid] if sid > 0 else p_h[-sid - 1]
        D1 = near * cphi
        D2 = max(spans[k, FAR], near + 1e-3) * cphi
        lum = ambient + (1.0 - ambient) * max(0.0, spans[k, NX] * light_dir[0] + spans[k, NY] * light_dir[1])
        fog = 1.0 - math.exp(-near / fog_m)
        y_top = int(math.floor(half_h - f_px * (h - cam_z) / D1))
        y_bot = int(math.ceil(half_h + f_px * cam_z / D1))
        for y in range(max(0, y_top), min(H, y_bot)):
            z = cam_z - (y + 0.5 - half_h) * D1 / f_px
            if sid > 0:
                _texture(el_tex[sid], spans[k, U], z, el_ca[sid], el_cb[sid], el_scale[sid], col)
            else:
                p = -sid - 1
                for ch in range(3):
                    if z < 0.5 * h:
                        col[ch] = p_bot[p, ch]
                    elif z < 0.86 * h:
                        col[ch] = p_top[p, ch]
                    else:
                        col[ch] = (0.85, 0.68, 0.55)[ch]
            _put(img, y, c, col, lum, fog, fog_c, gain)
        if h < cam_z:  # top surface seen from above
            yt2 = int(math.floor(half_h - f_px * (h - cam_z) / D2))
            lum_top = ambient + (1.0 - ambient) * 0.8
            for y in range(max(0, yt2), min(H, y_top)):
                for ch in range(3):
                    col[ch] = el_top[sid, ch] if sid > 0 else 0.2
                _put(img, y, c, col, lum_top, fog, fog_c, gain)


@nb.njit(cache=True)
def render(ids, ox, oy, res, cam_x, cam_y, cam_th, f_px, cam_z, ceil_z, max_dist_m,
           el_h, el_tex, el_ca, el_cb, el_top, el_scale, el_x0, el_y0,
           p_xy, p_r, p_h, p_top, p_bot,
           floor_a, floor_b, tile_m, ceil_c, light_c, light_period_m,
           light_dir, ambient, gain, fog_m, fog_c, img):
    """Render into img (H, W, 3) float32 (linear RGB in [0, 1] before noise).

    ids (Hm, Wm) int32 element raster (0 free); ox, oy, res: map origin and resolution (m);
    cam_*: camera pose (m, rad) and height (m); f_px: focal length (px); el_*: per-element tables
    (index = id); p_*: people (P,) as cylinders; light_dir (2,) unit vector; gain (3,) colour gain.
    """
    W = img.shape[1]
    spans = np.zeros((MAX_SPANS, 5))
    span_id = np.zeros(MAX_SPANS, np.int64)
    col = np.zeros(3)
    gx = (cam_x - ox) / res
    gy = (cam_y - oy) / res
    t_max = max_dist_m / res
    for c in range(W):
        phi = math.atan2(0.5 * W - (c + 0.5), f_px)
        a = cam_th + phi
        dx = math.cos(a)
        dy = math.sin(a)
        cphi = math.cos(phi)
        ns, wall_t, wall_id, wall_u, wall_nx, wall_ny = column_spans(
            ids, gx, gy, cam_x, cam_y, dx, dy, res, t_max, el_h, el_x0, el_y0, ceil_z, spans, span_id)
        ns = _people_spans(cam_x, cam_y, dx, dy, p_xy, p_r, wall_t, ns, spans, span_id)
        w_top, w_bot = _paint_wall(img, c, wall_t, wall_id, wall_u, wall_nx, wall_ny, cphi, f_px, cam_z, ceil_z,
                                   el_tex, el_ca, el_cb, el_scale, light_dir, ambient, gain, fog_m, fog_c, col)
        _paint_floor_and_ceiling(img, c, w_top, w_bot, cam_x, cam_y, dx, dy, cphi, f_px, cam_z, ceil_z,
                                 floor_a, floor_b, tile_m, ceil_c, light_c, light_period_m, ambient, gain, fog_m,
                                 fog_c, col)
        _paint_spans(img, c, ns, spans, span_id, cphi, f_px, cam_z, el_h, el_tex, el_ca, el_cb, el_top, el_scale,
                     p_h, p_top, p_bot, light_dir, ambient, gain, fog_m, fog_c, col)
