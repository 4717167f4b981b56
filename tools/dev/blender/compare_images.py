#!/usr/bin/env python3
"""PSNR between Obscura's and Cycles' renders of one scene (Radiance .hdr files, linear), over
the pixels where Obscura drew geometry, away from the silhouettes: the pixels that differ between
Obscura's two renders with a black and a white background are background, and they and their
neighbours are left out.
    compare_images.py OBSCURA.hdr CYCLES.hdr OBSCURA_ON_BLACK.hdr OBSCURA_ON_WHITE.hdr
Prints the PSNR of the display values (each channel clamped to [0, 1] and sRGB-encoded, as the
PNG holds them) and of the linear values clamped to [0, 1], and the mean signed difference."""
import math
import sys


def read_hdr(path):
    data = open(path, "rb").read()
    pos = 0
    while True:  # header lines up to the blank one
        end = data.index(b"\n", pos)
        line = data[pos:end]
        pos = end + 1
        if line == b"":
            break
    end = data.index(b"\n", pos)
    dims = data[pos:end].split()
    pos = end + 1
    height, width = int(dims[1]), int(dims[3])
    flip_y = dims[0] == b"+Y"  # +Y: the first scanline is the bottom row
    rows = []
    for _ in range(height):
        if width >= 8 and data[pos] == 2 and data[pos + 1] == 2:  # new run-length encoding, a channel at a time
            pos += 4
            channels = []
            for _c in range(4):
                out = bytearray()
                while len(out) < width:
                    n = data[pos]
                    pos += 1
                    if n > 128:
                        out += bytes([data[pos]]) * (n - 128)
                        pos += 1
                    else:
                        out += data[pos:pos + n]
                        pos += n
                channels.append(out)
            rgbe = [(channels[0][i], channels[1][i], channels[2][i], channels[3][i]) for i in range(width)]
        else:
            rgbe = [tuple(data[pos + 4 * i:pos + 4 * i + 4]) for i in range(width)]
            pos += 4 * width
        rows.append([(0.0, 0.0, 0.0) if e == 0 else tuple(c * math.ldexp(1.0, e - 136) for c in (r, g, b))
                     for r, g, b, e in rgbe])
    if flip_y:
        rows.reverse()
    return width, height, rows


def srgb(v):
    v = min(max(v, 0.0), 1.0)
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def main():
    ours, theirs, black, white = (read_hdr(p) for p in sys.argv[1:5])
    if ours[:2] != theirs[:2]:
        sys.exit("compare_images.py: sizes differ: %s against %s" % (ours[:2], theirs[:2]))
    se_display = se_linear = diff = 0.0
    n = 0
    w, h = ours[0], ours[1]
    background = [[any(abs(a - b) > 1e-3 for a, b in zip(black[2][y][x], white[2][y][x])) for x in range(w)]
                  for y in range(h)]
    for y in range(h):
        for x in range(w):
            # Background, or a silhouette pixel: Cycles' pixels there mix in the sky (its samples
            # spread over the pixel), Obscura's sample the centre alone.
            if any(background[min(max(y + dy, 0), h - 1)][min(max(x + dx, 0), w - 1)]
                   for dy in (-1, 0, 1) for dx in (-1, 0, 1)):
                continue
            for a, b in zip(ours[2][y][x], theirs[2][y][x]):
                se_display += (srgb(a) - srgb(b)) ** 2
                se_linear += (min(max(a, 0), 1) - min(max(b, 0), 1)) ** 2
                diff += a - b
                n += 1
    if n == 0:
        sys.exit("compare_images.py: no geometry pixels")
    psnr = lambda se: 10 * math.log10(1.0 / max(se / n, 1e-12))
    print("pixels %d  PSNR display %.1f dB  PSNR linear %.1f dB  mean(Obscura - Cycles) %+.4f"
          % (n // 3, psnr(se_display), psnr(se_linear), diff / n))


if __name__ == "__main__":
    main()
