#pragma once
// Expert references from recordings (INTERFACES.md `fivrs-cli reference` and `metrics
// --reference`): for each voxel of one anatomy's grid, the fraction of the expert recordings
// that removed it (float32, written as a plain NRRD on the anatomy's grid), and a recording's
// final-product score against such a reference (sim/metrics/FinalProduct.h). The removed voxels
// are removedMaskAt's, so the reference counts exactly what replay and the report show.
#include <memory>
#include <string>
#include <vector>

#include "core/Volume.h"
#include "io/recording/Recording.h"
#include "sim/metrics/FinalProduct.h"

namespace fivrs::recording {

// Adds recordings one at a time (a study's sessions need not all be in memory at once). Every
// recording must be of the first one's anatomy (SHA-256) on its grid.
class ExpertReferenceBuilder {
 public:
  // `source` names the recording in errors (its path). Throws std::runtime_error, naming it,
  // when its anatomy or grid differ from the first recording's.
  void add(const Recording& recording, const std::string& source);

  std::size_t sessions() const { return frequency_ ? frequency_->sessions() : 0; }
  // The fractions as a float32 volume on the recordings' grid; throws std::logic_error before add().
  std::shared_ptr<Volume> reference() const;

 private:
  std::unique_ptr<sim::RemovalFrequency> frequency_;
  std::string firstSource_, anatomy_, anatomySha256_;
};

// Reads each recording (readRecording) and builds their reference. Throws std::runtime_error
// naming the file that cannot be read or does not match the others; reader warnings (a file cut
// short...) go to *warnings, prefixed with the path.
std::shared_ptr<Volume> buildExpertReference(const std::vector<std::string>& recordings,
                                             std::vector<std::string>* warnings = nullptr);

// Why `path` cannot name a reference ("" when it can): a reference is a plain .nrrd, not a
// .seg.nrrd or another format. Lets a command refuse before reading any recording.
std::string expertReferencePathProblem(const std::string& path);

// Writes the reference as a float32 .nrrd (the NRRD writer: LPS, space directions and origin of
// the grid). False with *error saying which file and what to do.
bool saveExpertReference(const std::shared_ptr<Volume>& reference, const std::string& path, std::string* error);

// Reads a reference written by saveExpertReference. Throws std::runtime_error "<path>: ..." when
// the file cannot be read or is not a reference (not float32, or values outside 0..1).
std::shared_ptr<Volume> loadExpertReference(const std::string& path);

// The recording's final product against `reference`: its removed voxels' Dice with the expert
// cavity, the volume outside it and the cavity's volume, and per critical segment the closest
// approach the recording's critical_distance group measured. A critical segment without recorded
// distances (a recording made before the group existed, or a structure never measured) is left
// out of closestCriticalMm and named in notes: a distance computed afterwards from the removed
// voxels would measure the cavity, not the burr, and would read as the same number.
// Throws std::runtime_error when the reference is not on the recording's grid; `referenceName`
// names it there.
sim::FinalProductScore finalProductOf(const Recording& recording, const Volume& reference,
                                      const std::string& referenceName);

}  // namespace fivrs::recording
