#pragma once
// Puts changed boxes of the packed volume straight into the 3D texture that VTK's GPU ray caster
// already holds (glTexSubImage3D), instead of VTK's answer to Modified(): a whole re-upload that
// costs tens to hundreds of ms at 512^3. Bytes per drill tick then scale with the burr, not the
// volume.
//
// This relies on VTK 9.1 internals (vtkOpenGLGPUVolumeRayCastMapper::AssembledInputs, a single
// RGBA8 texture block). Every flush re-checks them and, when they do not hold (not uploaded yet,
// partitioned volume, another format, context lost), falls back to Modified() on the image, so
// the picture is right either way; stats() says which path ran.
#include <cstdint>
#include <vector>

#include <vtkSmartPointer.h>

#include "core/ImageGeometry.h"

class vtkGPUVolumeRayCastMapper;
class vtkImageData;

namespace fivrs {

struct UploadStats {
  std::uint64_t partialUploads = 0;  // glTexSubImage3D calls
  std::uint64_t partialBytes = 0;
  std::uint64_t fullUploads = 0;     // whole-texture uploads VTK made (seen after renders)
  std::uint64_t fullBytes = 0;
  std::uint64_t fallbacks = 0;       // flushes that had to ask VTK for a whole re-upload
  std::uint64_t lastFlushBytes = 0;  // bytes the last flush sent through glTexSubImage3D
};

class PartialTextureUploader {
 public:
  explicit PartialTextureUploader(vtkGPUVolumeRayCastMapper* mapper);
  ~PartialTextureUploader();
  PartialTextureUploader(const PartialTextureUploader&) = delete;
  PartialTextureUploader& operator=(const PartialTextureUploader&) = delete;

  // The image the mapper renders and the RGBA8 buffer its scalars wrap (i fastest). Drops
  // pending boxes: a new source is uploaded whole by VTK anyway.
  void setSource(vtkImageData* image, const std::uint8_t* rgba, const Index3& dims);

  // Remembers a box whose texels changed; the next flush() uploads it.
  void enqueue(const VoxelBox& box);
  bool hasPending() const { return !pending_.empty(); }

  // Uploads the pending boxes. Needs the mapper's GL context current: the scene calls it when the
  // mapper starts rendering. Returns false when it fell back to a whole re-upload.
  bool flush();
  // Called after each render: counts the whole-texture uploads VTK made.
  void afterRender();

  // Tests: take the Modified() path even where the partial one would work.
  void setForceFallback(bool force) { forceFallback_ = force; }
  bool forceFallback() const { return forceFallback_; }

  const UploadStats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

 private:
  struct Target;
  bool findTarget(Target* target) const;
  void upload(const Target& target, const VoxelBox& box);

  vtkGPUVolumeRayCastMapper* mapper_;
  vtkSmartPointer<vtkImageData> image_;
  const std::uint8_t* rgba_ = nullptr;
  Index3 dims_{0, 0, 0};
  std::vector<VoxelBox> pending_;
  bool forceFallback_ = false;
  std::uint64_t lastUploadTime_ = 0;  // VTK's UploadTime when we last looked
  UploadStats stats_;
};

}  // namespace fivrs
