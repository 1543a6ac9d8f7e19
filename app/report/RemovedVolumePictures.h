#pragma once
// The removed-volume view of a recording (core/RemovedVolume.h) on the recording's own anatomy,
// and its pictures rendered offscreen: what `fivrs-cli render REC --removed`, the session report
// and the Recordings dock show.
#include <QImage>

#include <memory>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "io/recording/Recording.h"
#include "render/RenderSettings.h"
#include "vtk_ext/OffscreenRenderer.h"

namespace fivrs::report {

struct RemovedView {
  std::shared_ptr<const Dataset> dataset;  // core/RemovedVolume.h's labels
  VoxelBox removed;                        // where the removed voxels are (empty: none)
};

// Throws std::runtime_error when the anatomy is not found (it is looked for next to the recording,
// or at `anatomyPath`) or does not match the recording.
RemovedView removedVolumeOf(const recording::Recording& recording, const std::string& anatomyPath = {});

struct View {
  double azimuthDeg = 0, elevationDeg = 0;
};

// One picture per view, `width` x `height`, looking at the removed voxels from the default
// (anterior) direction turned by each view, close enough that they fill about half the picture
// (the whole anatomy when nothing was removed). False with *why when no OpenGL display opens.
// `settings` as the user chose them; labels mode, and shadows off unless `keepShadows` (the removed
// voxels lie inside the faint intact anatomy, whose shadow would darken them all).
bool renderViews(const RemovedView& view, int width, int height, const std::vector<View>& views,
                 std::vector<RgbImage>* out, std::string* why, RenderSettings settings = {}, bool keepShadows = false);

// A rendered picture as a QImage (RGB888, its own copy of the pixels).
QImage toImage(const RgbImage& rgb);

}  // namespace fivrs::report
