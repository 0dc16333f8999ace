"""SliceCast for Python: vtkSliceCastVolumeMapper, a CPU volume mapper that takes the
place of vtkFixedPointVolumeRayCastMapper in a VTK pipeline (same input, same
vtkVolumeProperty, same camera, matching images).

    from slicecast import vtkSliceCastVolumeMapper

    mapper = vtkSliceCastVolumeMapper()  # was vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    volume.SetMapper(mapper)

Works with Debian's python3-vtk9, in any vtkRenderer built from `import vtk` or
`vtkmodules`.
"""

# The mapper's base classes (vtkVolumeMapper and its parents) live in VTK's own modules;
# importing them first lets the wrapped class find its bases.
import vtkmodules.vtkRenderingVolume  # noqa: F401

from .vtkRenderingSliceCast import vtkSliceCastVolumeMapper

__all__ = ["vtkSliceCastVolumeMapper"]
