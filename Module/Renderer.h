// The engine's face for callers (the VTK glue): a scene (volume, octree, transfer function),
// the settings of a frame, and the renderer that draws it into an RGBA buffer without any
// window or graphics library.
#pragma once

#include "Image.h"               // RGBAImage
#include "ObjectOrderRenderer.h" // ObjectOrderRenderer, FrameCounters
#include "RenderSettings.h"      // RenderSettings
#include "ViewSetup.h"           // Camera
#include "VolumeScene.h"         // Volume, VolumeScene, TransferFunction
