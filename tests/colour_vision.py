"""Colour vision helpers for the accessibility tests (numpy only).

* :func:`simulate` shows how a colour looks to someone with protanopia or deuteranopia,
  with the matrices of Machado, Oliveira and Fernandes (2009), severity 1, applied to
  linear RGB.
* :func:`delta_e_2000` is the CIEDE2000 colour difference of two sRGB colours (Sharma, Wu
  and Dalal, 2005): about 1 is the smallest difference a person notices side by side;
  10 and more is two colours nobody confuses in a figure.

Example
-------
>>> round(delta_e_2000("#000000", "#ffffff"), 1)
100.0
>>> simulate("#ffffff", "deuteranopia").round(3).tolist()
[1.0, 1.0, 1.0]
"""

from __future__ import annotations

import numpy as np
from matplotlib.colors import to_rgb

#: Machado et al. (2009), Table 1, severity 1.0: linear RGB in, linear RGB out.
MACHADO_MATRICES = {
    "protanopia": np.array(
        [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ]
    ),
    "deuteranopia": np.array(
        [
            [0.367322, 0.860646, -0.227968],
            [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881],
        ]
    ),
}

#: The ways of seeing the palette is checked under.
VISIONS = ("normal", "protanopia", "deuteranopia")

# sRGB (D65) to CIE XYZ, and the D65 white point.
_RGB_TO_XYZ = np.array(
    [
        [0.4124564, 0.3575761, 0.1804375],
        [0.2126729, 0.7151522, 0.0721750],
        [0.0193339, 0.1191920, 0.9503041],
    ]
)
_WHITE = _RGB_TO_XYZ @ np.ones(3)


def to_linear(srgb: np.ndarray) -> np.ndarray:
    """sRGB components in [0, 1] to linear light."""
    srgb = np.asarray(srgb, dtype=float)
    return np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)


def to_srgb(linear: np.ndarray) -> np.ndarray:
    """Linear light in [0, 1] back to sRGB components."""
    linear = np.clip(linear, 0.0, 1.0)
    return np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)


def simulate(colour: object, vision: str) -> np.ndarray:
    """``colour`` (any matplotlib colour) as seen with ``vision``, as sRGB in [0, 1]."""
    rgb = np.array(to_rgb(colour))
    if vision == "normal":
        return rgb
    return to_srgb(MACHADO_MATRICES[vision] @ to_linear(rgb))


def to_lab(srgb: np.ndarray) -> np.ndarray:
    """sRGB in [0, 1] to CIE L*a*b* (D65)."""
    xyz = _RGB_TO_XYZ @ to_linear(srgb) / _WHITE
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def delta_e_lab(lab1: np.ndarray, lab2: np.ndarray) -> float:
    """CIEDE2000 difference of two L*a*b* colours (the formula of Sharma et al., 2005)."""
    (l1, a1, b1), (l2, a2, b2) = lab1, lab2
    c_mean = (np.hypot(a1, b1) + np.hypot(a2, b2)) / 2
    g = 0.5 * (1 - np.sqrt(c_mean**7 / (c_mean**7 + 25**7)))
    a1p, a2p = (1 + g) * a1, (1 + g) * a2
    c1p, c2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p = np.degrees(np.arctan2(b1, a1p)) % 360 if c1p else 0.0
    h2p = np.degrees(np.arctan2(b2, a2p)) % 360 if c2p else 0.0
    dl, dc = l2 - l1, c2p - c1p
    dh = h2p - h1p
    if c1p * c2p == 0:
        dh = 0.0
    elif dh > 180:
        dh -= 360
    elif dh < -180:
        dh += 360
    d_big_h = 2 * np.sqrt(c1p * c2p) * np.sin(np.radians(dh / 2))
    l_mean, cp_mean = (l1 + l2) / 2, (c1p + c2p) / 2
    if c1p * c2p == 0:
        h_mean = h1p + h2p
    elif abs(h1p - h2p) <= 180:
        h_mean = (h1p + h2p) / 2
    else:
        h_mean = (h1p + h2p + 360) / 2 if h1p + h2p < 360 else (h1p + h2p - 360) / 2
    t = (
        1
        - 0.17 * np.cos(np.radians(h_mean - 30))
        + 0.24 * np.cos(np.radians(2 * h_mean))
        + 0.32 * np.cos(np.radians(3 * h_mean + 6))
        - 0.20 * np.cos(np.radians(4 * h_mean - 63))
    )
    s_l = 1 + 0.015 * (l_mean - 50) ** 2 / np.sqrt(20 + (l_mean - 50) ** 2)
    s_c = 1 + 0.045 * cp_mean
    s_h = 1 + 0.015 * cp_mean * t
    rotation = -2 * np.sqrt(cp_mean**7 / (cp_mean**7 + 25**7))
    rotation *= np.sin(np.radians(60 * np.exp(-(((h_mean - 275) / 25) ** 2))))
    return float(
        np.sqrt(
            (dl / s_l) ** 2
            + (dc / s_c) ** 2
            + (d_big_h / s_h) ** 2
            + rotation * (dc / s_c) * (d_big_h / s_h)
        )
    )


def delta_e_2000(colour1: object, colour2: object, vision: str = "normal") -> float:
    """CIEDE2000 difference of two matplotlib colours, as seen with ``vision``."""
    return delta_e_lab(to_lab(simulate(colour1, vision)), to_lab(simulate(colour2, vision)))
