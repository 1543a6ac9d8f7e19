#pragma once
// The removed-volume view of a recording (core/RemovedVolume.h) on the recording's own anatomy,
// and its pictures rendered offscreen: what `fivrs-cli render REC --removed`, the session report
// and the Recordings dock show.
#include <memory>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "io/recording/Recording.h"
#include "vtk_ext/OffscreenRenderer.h"

namespace fivrs::report {

// Throws std::runtime_error when the anatomy is not found (it is looked for next to the recording,
// or at `anatomyPath`) or does not match the recording.
std::shared_ptr<const Dataset> removedVolumeOf(const recording::Recording& recording, const std::string& anatomyPath = {});

struct View {
  double azimuthDeg = 0, elevationDeg = 0;
};

// One picture per view, `width` x `height`. False with *why when no OpenGL display can be opened.
bool renderViews(std::shared_ptr<const Dataset> dataset, int width, int height, const std::vector<View>& views,
                 std::vector<RgbImage>* out, std::string* why);

}  // namespace fivrs::report
