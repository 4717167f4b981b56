"""Parametric meshes: positions, normals, UVs (glTF convention: v down the image) and indices."""
import math


def grid(nu, nv, f):
    """f(u, v) -> (position, normal); u, v in [0,1]; UV = (u, v)."""
    pos, nrm, uvs, idx = [], [], [], []
    for j in range(nv + 1):
        for i in range(nu + 1):
            u, v = i / nu, j / nv
            p, n = f(u, v)
            pos.append(p)
            nrm.append(n)
            uvs.append((u, v))
    for j in range(nv):
        for i in range(nu):
            a = j * (nu + 1) + i
            b, c, d = a + 1, a + nu + 1, a + nu + 2
            idx += [a, c, b, b, c, d]
    return {"positions": pos, "normals": nrm, "uvs": uvs, "indices": idx}


def sphere(radius=1.0, segments=64, rings=32):
    def f(u, v):
        theta, phi = u * 2 * math.pi, v * math.pi
        n = (-math.sin(phi) * math.sin(theta), math.cos(phi), -math.sin(phi) * math.cos(theta))
        return tuple(radius * c for c in n), n
    return grid(segments, rings, f)


def torus(major=1.0, minor=0.35, segments=96, sides=48):
    def f(u, v):
        a, b = u * 2 * math.pi, v * 2 * math.pi
        n = (math.cos(b) * math.cos(a), math.sin(b), math.cos(b) * math.sin(a))
        c = (major * math.cos(a), 0.0, major * math.sin(a))
        return tuple(ci + minor * ni for ci, ni in zip(c, n)), n
    return grid(segments, sides, f)


def plane(size=1.0, divisions=1, y=0.0, uv_scale=1.0):
    """A square in the XZ plane facing +Y."""
    def f(u, v):
        return ((u - 0.5) * size, y, (v - 0.5) * size), (0.0, 1.0, 0.0)
    g = grid(divisions, divisions, f)
    g["uvs"] = [(u * uv_scale, v * uv_scale) for u, v in g["uvs"]]
    return g


def box(size=1.0):
    h = size / 2
    faces = [((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    pos, nrm, uvs, idx = [], [], [], []
    for n, right, up in faces:
        base = len(pos)
        for (su, sv) in [(-1, 1), (1, 1), (-1, -1), (1, -1)]:
            pos.append(tuple(h * (n[k] + su * right[k] + sv * up[k]) for k in range(3)))
            nrm.append(n)
            uvs.append(((su + 1) / 2, (1 - sv) / 2))
        idx += [base, base + 2, base + 1, base + 1, base + 2, base + 3]
    return {"positions": pos, "normals": nrm, "uvs": uvs, "indices": idx}


def lathe(profile, segments=64):
    """Surface of revolution about +Y of profile [(r, y), ...] (bottom to top); smooth normals."""
    rings = len(profile) - 1
    def f(u, v):
        k = v * rings
        j = min(int(k), rings - 1)
        t = k - j
        r = profile[j][0] * (1 - t) + profile[j + 1][0] * t
        y = profile[j][1] * (1 - t) + profile[j + 1][1] * t
        dr = profile[j + 1][0] - profile[j][0]
        dy = profile[j + 1][1] - profile[j][1]
        a = u * 2 * math.pi
        nx, ny = dy, -dr
        l = math.hypot(nx, ny) or 1.0
        nx, ny = nx / l, ny / l
        return (r * math.cos(a), y, r * math.sin(a)), (nx * math.cos(a), ny, nx * math.sin(a))
    return grid(segments, rings, f)


def teapot_body():
    """A teapot-like body of revolution (belly, shoulder, lid and knob)."""
    profile = [(0.001, -0.75), (0.55, -0.72), (0.85, -0.5), (0.98, -0.15), (0.95, 0.2), (0.8, 0.45),
               (0.6, 0.55), (0.62, 0.6), (0.45, 0.68), (0.25, 0.75), (0.12, 0.8), (0.15, 0.9), (0.001, 0.98)]
    # Subdivide the profile with Catmull-Rom for a smooth silhouette.
    fine = []
    for i in range(len(profile) - 1):
        p0 = profile[max(i - 1, 0)]
        p1, p2 = profile[i], profile[i + 1]
        p3 = profile[min(i + 2, len(profile) - 1)]
        for s in range(8):
            t = s / 8
            fine.append(tuple(0.5 * ((2 * p1[k]) + (-p0[k] + p2[k]) * t + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * t * t +
                                     (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * t * t * t) for k in range(2)))
    fine.append(profile[-1])
    fine = [(max(r, 0.001), y) for r, y in fine]
    return lathe(fine, 96)
