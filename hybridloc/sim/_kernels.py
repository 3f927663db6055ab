"""Numba kernels of the simulator: camera column ray casting and analytic people (circles) for the LiDAR.

Camera model (``render``): one ray per image column through the element-id raster (grid DDA in
cell units). The ray passes over obstacles lower than the ceiling, recording up to ``_MAXS``
spans (entry / exit distance, element id, texture coordinate), and stops at the first element as
tall as the ceiling. Each column is then painted back to front: ceiling and floor (by the
distance at which each pixel row meets them), the wall, then the low obstacles and people (front
face from the floor to the element's height, top surface where the camera looks down on it).
Pinhole projection with square pixels: row(z, D) = H/2 - f (z - camera height) / D, with D the
depth along the optical axis. Measured by ``benchmarks/bench_sim.py``.

The kernels are single-threaded on purpose: on the shared 2-core machine a ``parallel=True``
kernel for one pose / one image was slower than a serial one (LiDAR fan of 1150 beams: 21 ms
parallel vs 1.0 ms serial; image: 45 ms vs 27 ms, measured at load average ~8).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc._raycast import _cast

_MAXS = 12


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
    H, W = img.shape[0], img.shape[1]
    Hm, Wm = ids.shape
    half_h = 0.5 * H
    P = p_xy.shape[0]
    s_near = np.zeros(_MAXS)
    s_far = np.zeros(_MAXS)
    s_id = np.zeros(_MAXS, np.int64)
    s_u = np.zeros(_MAXS)
    s_nx = np.zeros(_MAXS)
    s_ny = np.zeros(_MAXS)
    col = np.zeros(3)
    for c in range(W):
        phi = math.atan2(0.5 * W - (c + 0.5), f_px)
        a = cam_th + phi
        dx = math.cos(a)
        dy = math.sin(a)
        cphi = math.cos(phi)
        ns = 0
        wall_t = -1.0
        wall_id = 0
        wall_u = 0.0
        wall_nx = 0.0
        wall_ny = 0.0
        # ---- DDA through the id raster (cell units)
        gx = (cam_x - ox) / res
        gy = (cam_y - oy) / res
        ix = int(math.floor(gx))
        iy = int(math.floor(gy))
        tmax = max_dist_m / res
        step_x = 1 if dx > 0 else -1
        step_y = 1 if dy > 0 else -1
        inf = 1e300
        tdx = abs(1.0 / dx) if abs(dx) > 1e-12 else inf
        tdy = abs(1.0 / dy) if abs(dy) > 1e-12 else inf
        tx = ((ix + 1 - gx) / dx if dx > 0 else (ix - gx) / dx) if abs(dx) > 1e-12 else inf
        ty = ((iy + 1 - gy) / dy if dy > 0 else (iy - gy) / dy) if abs(dy) > 1e-12 else inf
        cur = 0
        if 0 <= ix < Wm and 0 <= iy < Hm:
            cur = ids[iy, ix]
        if cur > 0 and el_h[cur] >= ceil_z:
            cur = 0  # camera inside a wall: ignore it
        while True:
            if tx < ty:
                t = tx
                tx += tdx
                ix += step_x
                side = 0
            else:
                t = ty
                ty += tdy
                iy += step_y
                side = 1
            if t > tmax or ix < 0 or ix >= Wm or iy < 0 or iy >= Hm:
                if cur > 0 and ns > 0:
                    s_far[ns - 1] = t * res
                break
            nid = ids[iy, ix]
            if nid == cur:
                continue
            tm = t * res
            if cur > 0 and ns > 0:
                s_far[ns - 1] = tm
            if nid > 0:
                hx = cam_x + dx * tm
                hy = cam_y + dy * tm
                if side == 0:
                    u = hy - el_y0[nid]
                    nx = -float(step_x)
                    ny = 0.0
                else:
                    u = hx - el_x0[nid]
                    nx = 0.0
                    ny = -float(step_y)
                if el_h[nid] >= ceil_z:
                    wall_t = tm
                    wall_id = nid
                    wall_u = u
                    wall_nx = nx
                    wall_ny = ny
                    break
                if ns < _MAXS:
                    s_near[ns] = tm
                    s_far[ns] = tm + res
                    s_id[ns] = nid
                    s_u[ns] = u
                    s_nx[ns] = nx
                    s_ny[ns] = ny
                    ns += 1
            cur = nid
        # ---- people: ray / circle intersections (world metres)
        for p in range(P):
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
            if t0 <= 0.0 or (wall_t > 0 and t0 >= wall_t) or ns >= _MAXS:
                continue
            hx = ocx + dx * t0
            hy = ocy + dy * t0
            s_near[ns] = t0
            s_far[ns] = -bb + sq
            s_id[ns] = -(p + 1)
            s_u[ns] = math.atan2(hy, hx) * p_r[p]
            s_nx[ns] = hx / p_r[p]
            s_ny[ns] = hy / p_r[p]
            ns += 1
        # ---- the wall's rows (full height), then the background outside them
        w_top = H
        w_bot = H
        if wall_t > 0:
            D = wall_t * cphi
            w_top = max(0, int(math.floor(half_h - f_px * (ceil_z - cam_z) / D)))
            w_bot = min(H, int(math.ceil(half_h + f_px * cam_z / D)))
            lum = ambient + (1.0 - ambient) * max(0.0, wall_nx * light_dir[0] + wall_ny * light_dir[1])
            fog = 1.0 - math.exp(-wall_t / fog_m)
            for y in range(w_top, w_bot):
                z = cam_z - (y + 0.5 - half_h) * D / f_px
                _texture(el_tex[wall_id], wall_u, z, el_ca[wall_id], el_cb[wall_id], el_scale[wall_id], col)
                _put(img, y, c, col, lum, fog, fog_c, gain)
        # ceiling above the horizon, floor below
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
                fog = 1.0 - math.exp(-tg / fog_m)
                _put(img, y, c, col, lum, fog, fog_c, gain)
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
        # ---- low spans, far to near
        order = np.argsort(-s_near[:ns])
        for q in range(ns):
            k = order[q]
            sid = s_id[k]
            if sid > 0:
                h = el_h[sid]
            else:
                h = p_h[-sid - 1]
            D1 = s_near[k] * cphi
            D2 = max(s_far[k], s_near[k] + 1e-3) * cphi
            lum = ambient + (1.0 - ambient) * max(0.0, s_nx[k] * light_dir[0] + s_ny[k] * light_dir[1])
            fog = 1.0 - math.exp(-s_near[k] / fog_m)
            y_top = int(math.floor(half_h - f_px * (h - cam_z) / D1))
            y_bot = int(math.ceil(half_h + f_px * cam_z / D1))
            for y in range(max(0, y_top), min(H, y_bot)):
                z = cam_z - (y + 0.5 - half_h) * D1 / f_px
                if sid > 0:
                    _texture(el_tex[sid], s_u[k], z, el_ca[sid], el_cb[sid], el_scale[sid], col)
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
                    if sid > 0:
                        for ch in range(3):
                            col[ch] = el_top[sid, ch]
                    else:
                        for ch in range(3):
                            col[ch] = 0.2
                    _put(img, y, c, col, lum_top, fog, fog_c, gain)


@nb.njit(cache=True)
def people_ranges(sx, sy, sth, beams, p_xy, p_r, ranges):
    """Shorten ranges (B,) in place where beams from the sensor pose hit circles p_xy (P, 2), p_r (P,).

    A circle containing the sensor is ignored.
    """
    P = p_xy.shape[0]
    B = beams.shape[0]
    for p in range(P):
        ocx = sx - p_xy[p, 0]
        ocy = sy - p_xy[p, 1]
        cc = ocx * ocx + ocy * ocy - p_r[p] * p_r[p]
        if cc <= 0.0:
            continue
        dist = math.sqrt(ocx * ocx + ocy * ocy)
        for j in range(B):
            a = sth + beams[j]
            dx = math.cos(a)
            dy = math.sin(a)
            bb = ocx * dx + ocy * dy
            if bb >= 0.0:
                continue
            disc = bb * bb - cc
            if disc <= 0.0:
                continue
            t0 = -bb - math.sqrt(disc)
            if t0 < ranges[j] and t0 <= dist:
                ranges[j] = t0


@nb.njit(cache=True, inline="always")
def _splitmix64(x):
    x = (x + np.uint64(0x9E3779B97F4A7C15)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = x
    z = ((z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = ((z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    return z ^ (z >> np.uint64(31))


@nb.njit(cache=True)
def finish_image(img, seed, sigma, out):
    """out (H, W, 3) uint8 = clip(255 img + noise + 0.5) with zero-mean pixel noise of std ``sigma``.

    The noise is the sum of four 16-bit uniforms per value (Irwin-Hall, close to Gaussian, bounded at
    ±3.46 sigma) from a counter-based generator (splitmix64 of seed and value index): no global random
    state, the same seed gives the same image.
    """
    H, W, C = img.shape
    n = H * W * C
    flat = img.reshape(n)
    o = out.reshape(n)
    s = np.uint64(seed)
    m16 = np.uint64(0xFFFF)
    scale = sigma * math.sqrt(3.0) / 65536.0  # sum of 4 U(0, 65536): mean 131072, var 4 * 65536² / 12
    for i in range(n):
        z = 0.0
        if sigma > 0:
            r = _splitmix64(s ^ np.uint64(i))
            t = float(r & m16) + float((r >> np.uint64(16)) & m16) + float((r >> np.uint64(32)) & m16) \
                + float(r >> np.uint64(48))
            z = (t - 131070.0) * scale
        v = flat[i] * 255.0 + z + 0.5
        o[i] = 0 if v < 0 else (255 if v >= 255 else np.uint8(v))


@nb.njit(cache=True)
def cast_fan(gx, gy, theta, beams, tmax, occ):
    """One beam fan (B,) in cells from the cell-unit point (gx, gy) with heading theta: the same DDA as
    ``hybridloc._raycast`` (grid.raycast_poses), single-threaded (cheaper than a parallel kernel for one pose)."""
    b = beams.shape[0]
    out = np.empty(b)
    for j in range(b):
        a = theta + beams[j]
        out[j] = _cast(gx, gy, math.cos(a), math.sin(a), tmax, occ)
    return out
