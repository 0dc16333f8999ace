"""A VTK Python script changes mapper with one line. Examples/Python/render_head.py renders
with SliceCast; a copy in which only its mapper import names
vtkFixedPointVolumeRayCastMapper instead renders the same scene with VTK's own CPU mapper.
Both run as scripts; their PNGs must match.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \
        test_swap_mapper.py Examples/Python/render_head.py OUT_DIR
"""
import difflib
import math
import os
import subprocess
import sys
import unittest

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

OUT = sys.argv.pop(2)
SCRIPT = sys.argv.pop(1)
OURS = "from slicecast import vtkSliceCastVolumeMapper as VolumeMapper\n"
THEIRS = "from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper as VolumeMapper\n"


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(float)


class SwapMapperTest(unittest.TestCase):
    def test_one_line_swaps_the_mapper(self):
        with open(SCRIPT) as f:
            original = f.readlines()
        self.assertEqual(original.count(OURS), 1, "the script's mapper import is not where expected")
        swapped = [THEIRS if line == OURS else line for line in original]
        changed = [line for line in difflib.unified_diff(original, swapped, n=0)
                   if line[:1] in "+-" and not line.startswith(("+++", "---"))]
        self.assertEqual(len(changed), 2, "".join(changed))  # one line out, one line in
        os.makedirs(OUT, exist_ok=True)
        fixed_script = os.path.join(OUT, "render_head_fixedpoint.py")
        with open(fixed_script, "w") as f:
            f.writelines(swapped)

        images = {}
        for name, script in (("slicecast", SCRIPT), ("fixedpoint", fixed_script)):
            png = os.path.join(OUT, f"swap_{name}.png")
            run = subprocess.run([sys.executable, script, "-o", png, "--size", "301"],
                                 capture_output=True, text=True, timeout=300)
            print(f"\n{name}: {run.stdout.strip()} {run.stderr.strip()}")
            self.assertEqual(run.returncode, 0, run.stderr)
            expected = "vtkSliceCastVolumeMapper" if name == "slicecast" else "vtkFixedPointVolumeRayCastMapper"
            self.assertIn(expected, run.stdout)
            images[name] = read_png(png)

        a, b = images["fixedpoint"], images["slicecast"]
        self.assertEqual(a.shape, b.shape)
        mse = numpy.mean(((a - b) / 255.0) ** 2)
        value = math.inf if mse == 0 else -10.0 * math.log10(mse)
        lit = int((a > 8).sum())
        print(f"one-line swap: SliceCast vs fixed point {value:.2f} dB over the whole image "
              f"(floor 35), {lit} lit channels")
        self.assertGreater(lit, a.size // 10)
        self.assertGreaterEqual(value, 35.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
