"""Every public method of vtkFixedPointVolumeRayCastMapper exists on vtkSliceCastVolumeMapper,
or is one of the fixed-point mapper's internals named below, which a program that swaps the
class in does not call: the hooks its templated ray-cast functions use (public only for
them), its tables and helpers, and its ray bookkeeping.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 test_fixed_point_api.py
"""
import unittest

from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
from slicecast import vtkSliceCastVolumeMapper

# The fixed-point mapper's internals, by kind; each is documented in its header as used by
# its own helpers (vtkFixedPointVolumeRayCast*Helper) or as a per-ray computation.
INTERNALS = {
    # The passes of its renderer, public for its helpers.
    "PerImageInitialization", "PerVolumeInitialization", "PerSubVolumeInitialization",
    "RenderSubVolume", "DisplayRenderedImage", "CreateCanonicalView",
    # Its helpers and what they read.
    "GetCompositeHelper", "GetCompositeShadeHelper", "GetCompositeGOHelper",
    "GetCompositeGOShadeHelper", "GetMIPHelper", "GetRayCastImage", "SetRayCastImage",
    "GetRenderWindow", "GetVolume", "GetCurrentScalars", "GetPreviousScalars", "GetRowBounds",
    "GetFlipMIPComparison", "GetShadingRequired", "GetGradientOpacityRequired",
    "ShouldUseNearestNeighborInterpolation",
    # Its fixed-point tables.
    "GetColorTable", "GetScalarOpacityTable", "GetGradientOpacityTable",
    "GetDiffuseShadingTable", "GetSpecularShadingTable", "GetTableShift", "GetTableScale",
    "LookupColorUC", "LookupDependentColorUC",
    # Its rays, in fixed point.
    "ComputeRayInfo", "InitializeRayInfo", "FixedPointIncrement", "ShiftVectorDown",
    "ToFixedPointDirection", "ToFixedPointPosition", "GetFloatTripleFromPointer",
    "GetUIntTripleFromPointer", "CheckIfCropped", "CheckMinMaxVolumeFlag",
    "CheckMIPMinMaxVolumeFlag",
}


def public_methods(cls):
    return {name for name in dir(cls) if not name.startswith("_")}


class FixedPointApi(unittest.TestCase):
    def test_every_public_method_exists_or_is_an_internal(self):
        missing = public_methods(vtkFixedPointVolumeRayCastMapper) - public_methods(
            vtkSliceCastVolumeMapper)
        self.assertEqual(sorted(missing - INTERNALS), [],
                         "methods of the fixed-point mapper that SliceCast lacks")

    def test_the_internals_list_names_only_what_is_missing(self):
        # A name that SliceCast has, or the fixed-point mapper lacks, does not belong here.
        theirs = public_methods(vtkFixedPointVolumeRayCastMapper)
        ours = public_methods(vtkSliceCastVolumeMapper)
        self.assertEqual(sorted(n for n in INTERNALS if n not in theirs or n in ours), [])

    def test_the_drop_in_calls(self):
        mapper = vtkSliceCastVolumeMapper()
        self.assertEqual(mapper.GetEstimatedRenderTime(None), 0.0)
        self.assertEqual(mapper.ComputeRequiredImageSampleDistance(0.1, None), 1.0)
        mapper.AbortRender()  # between frames: forgotten by the next one
        self.assertEqual((mapper.GetAutoAdjustSampleDistancesMinValue(),
                          mapper.GetAutoAdjustSampleDistancesMaxValue()), (0, 1))
        mapper.SetSampleDistance(0.25)
        mapper.LockSampleDistanceToInputSpacingOn()
        self.assertEqual(mapper.GetSampleDistance(), 0.25)


if __name__ == "__main__":
    unittest.main()
