"""Read and write the images map_server uses (PGM, PNG) with numpy and zlib only.

Pillow is not part of the robot-side runtime (numpy, scikit-learn, pyyaml), so this module
decodes binary/ASCII PGM and non-interlaced PNG itself, and writes 8-bit PNG and PGM.
"""
import struct
import zlib
from pathlib import Path

import numpy as np

from ..errors import MapImageError

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def read_image(path):
    """Read a PGM or PNG file as a ``(H, W)`` uint8 grey image, row 0 at the top.

    Colour images are reduced to grey as map_server does (mean of the colour channels);
    alpha is ignored. 16-bit images are scaled to 8 bits.
    Raises :class:`MapImageError` naming the file when it is missing or cannot be decoded.
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise MapImageError(f"{path}: cannot read the map image ({exc.strerror})") from None
    try:
        if data.startswith(PNG_SIGNATURE):
            return _decode_png(data)
        if data[:2] in (b"P5", b"P2"):
            return _decode_pgm(data)
    except (ValueError, IndexError, zlib.error, struct.error) as exc:
        raise MapImageError(f"{path}: corrupt or truncated image ({exc})") from None
    raise MapImageError(f"{path}: not a PGM (P2/P5) or PNG image")


def _decode_pgm(data):
    tokens, pos = [], 2
    while len(tokens) < 3:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        tokens.append(int(data[pos:end]))
        pos = end
    width, height, maxval = tokens
    if width <= 0 or height <= 0 or not 0 < maxval < 65536:
        raise ValueError(f"bad PGM header {width}x{height} maxval {maxval}")
    if data[:2] == b"P2":
        values = np.array(data[pos:].split(), dtype=np.int64)
    else:
        pos += 1  # the single whitespace byte after maxval
        dtype = np.dtype(">u2") if maxval > 255 else np.uint8
        values = np.frombuffer(data, dtype=dtype, count=width * height, offset=pos)
    if values.size != width * height:
        raise ValueError(f"expected {width * height} pixels, found {values.size}")
    image = values.reshape(height, width).astype(np.float64)
    return np.round(image * (255.0 / maxval)).astype(np.uint8)


def _decode_png(data):
    pos, idat, header, palette = 8, [], None, None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if len(body) != length:
            raise ValueError(f"chunk {kind!r} is cut short")
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = np.frombuffer(body, np.uint8).reshape(-1, 3)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    if header is None or not idat:
        raise ValueError("no IHDR or IDAT chunk")
    width, height, depth, colour, _, _, interlace = header
    if interlace:
        raise ValueError("interlaced PNG is not supported; save it without interlacing")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    bits = depth * channels
    row_bytes = (width * bits + 7) // 8
    raw = zlib.decompress(b"".join(idat))
    if len(raw) < height * (row_bytes + 1):
        raise ValueError("image data is cut short")
    rows = _unfilter(raw, height, row_bytes, max(1, bits // 8))
    if depth < 8:
        bitsplit = np.unpackbits(rows, axis=1)[:, : width * depth]
        weights = 1 << np.arange(depth - 1, -1, -1)
        samples = bitsplit.reshape(height, width, depth) @ weights
        if colour == 0:
            samples = samples * (255 // ((1 << depth) - 1))
        pixels = samples.reshape(height, width, 1)
    elif depth == 16:
        pixels = rows.view(">u2").reshape(height, width, channels) // 257
    else:
        pixels = rows.reshape(height, width, channels)
    if colour == 3:
        if palette is None:
            raise ValueError("palette image without PLTE chunk")
        pixels = palette[pixels[:, :, 0]]
    elif colour in (4, 6):
        pixels = pixels[:, :, :-1]  # drop alpha
    return np.round(pixels.astype(np.float64).mean(axis=2)).astype(np.uint8)


def _unfilter(raw, height, row_bytes, bpp):
    """Undo PNG's per-row filters; returns ``(height, row_bytes)`` uint8."""
    out = np.zeros((height, row_bytes), np.uint8)
    prev = np.zeros(row_bytes, np.uint8)
    stride = row_bytes + 1
    for y in range(height):
        kind = raw[y * stride]
        line = np.frombuffer(raw, np.uint8, row_bytes, y * stride + 1).copy()
        if kind == 1:  # Sub: running sum per channel, modulo 256
            for c in range(bpp):
                line[c::bpp] = np.cumsum(line[c::bpp], dtype=np.uint8)
        elif kind == 2:  # Up
            line += prev
        elif kind in (3, 4):  # Average, Paeth: each byte depends on the one before it
            line = _unfilter_sequential(kind, line, prev, bpp)
        elif kind != 0:
            raise ValueError(f"unknown PNG filter {kind} in row {y}")
        out[y] = line
        prev = line
    return out


def _unfilter_sequential(kind, line, prev, bpp):
    cur = [int(v) for v in line]
    up = [int(v) for v in prev]
    for i in range(len(cur)):
        left = cur[i - bpp] if i >= bpp else 0
        upleft = up[i - bpp] if i >= bpp else 0
        if kind == 3:
            pred = (left + up[i]) // 2
        else:
            p = left + up[i] - upleft
            pa, pb, pc = abs(p - left), abs(p - up[i]), abs(p - upleft)
            pred = left if pa <= pb and pa <= pc else up[i] if pb <= pc else upleft
        cur[i] = (cur[i] + pred) & 0xFF
    return np.array(cur, np.uint8)


def write_png(path, image):
    """Write a ``(H, W)`` grey or ``(H, W, 3)`` RGB uint8 array as a PNG file."""
    image = np.ascontiguousarray(image, dtype=np.uint8)
    height, width = image.shape[:2]
    colour = 0 if image.ndim == 2 else 2
    rows = image.reshape(height, -1)
    raw = np.hstack([np.zeros((height, 1), np.uint8), rows]).tobytes()

    def chunk(kind, body):
        crc = zlib.crc32(kind + body) & 0xFFFFFFFF
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", crc)

    header = struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0)
    Path(path).write_bytes(PNG_SIGNATURE + chunk(b"IHDR", header)
                           + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def write_pgm(path, image):
    """Write a ``(H, W)`` uint8 array as a binary PGM (P5), as map_saver does."""
    image = np.ascontiguousarray(image, dtype=np.uint8)
    height, width = image.shape
    Path(path).write_bytes(b"P5\n%d %d\n255\n" % (width, height) + image.tobytes())
