#!/usr/bin/env python3
"""Writes tests/render/flip_cases/: pairs of small images with NVIDIA flip-evaluator's
LDR-FLIP mean and 95th percentile for each, the values the C++ perceptual error
(renderer/render/perceptual_error.hpp) is tested against. The images are drawn from a
fixed seed, so a rerun changes nothing unless flip-evaluator does.
Needs: pip install flip-evaluator numpy pillow."""
import json
import pathlib
import sys

import flip_evaluator as flip
import numpy as np
from PIL import Image

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2] / "tests/render/flip_cases")
out.mkdir(parents=True, exist_ok=True)
rng = np.random.default_rng(2011)
W, H = 96, 64
y, x = np.mgrid[0:H, 0:W] / np.array([H, W]).reshape(2, 1, 1)


def rgb(r, g, b):
    return np.clip(np.stack([r, g, b], axis=-1), 0.0, 1.0)


base = rgb(x, 0.5 * y + 0.2, 1.0 - x)
checker = ((np.floor(x * 12) + np.floor(y * 8)) % 2).astype(float)
cases = {
    # A gradient against itself a little brighter: colour error only.
    "gradient-brighter": (base, rgb(*np.moveaxis(base * 1.08 + 0.02, -1, 0))),
    # Hard edges against the same edges softened: the feature term.
    "checker-soft": (rgb(checker, checker, checker),
                     rgb(*[(checker + np.roll(checker, 1, 1) + np.roll(checker, 1, 0)) / 3] * 3)),
    # Colour noise over a dark scene: Hunt's adjustment at low lightness.
    "dark-noise": (base * 0.15, np.clip(base * 0.15 + rng.normal(0, 0.04, base.shape), 0, 1)),
    # A hue shift of saturated colours.
    "hue-shift": (rgb(checker, 1 - checker, 0.3 + 0 * x), rgb(0.8 * checker + 0.1, 1 - checker, 0.6 * checker)),
}
expected = {}
for name, (reference, test) in cases.items():
    for suffix, image in (("reference", reference), ("test", test)):
        Image.fromarray(np.round(image * 255).astype(np.uint8), "RGB").convert("RGBA").save(out / f"{name}-{suffix}.png")
    error_map, mean, _ = flip.evaluate(str(out / f"{name}-reference.png"), str(out / f"{name}-test.png"), "LDR",
                                       applyMagma=False)
    expected[name] = {"mean": round(float(mean), 6), "p95": round(float(np.percentile(error_map, 95)), 6)}
    print(f"{name}: FLIP mean {mean:.6f}")
(out / "expected.json").write_text(json.dumps(expected, indent=2) + "\n")
