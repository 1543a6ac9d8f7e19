#include "PartialTextureUploader.h"

#include <vtk_glew.h>  // VTK's GL loader: the same function pointers VTK itself calls

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkTextureObject.h>
#include <vtkVolumeInputHelper.h>
#include <vtkVolumeTexture.h>

namespace fivrs {

namespace {
// More boxes than this in one flush are merged into their bounding box: one call is cheaper
// than many tiny ones, and a drill tick rarely produces more than a handful.
constexpr std::size_t kMaxBoxesPerFlush = 16;

vtkVolumeTexture* volumeTexture(vtkGPUVolumeRayCastMapper* mapper) {
  auto* gl = vtkOpenGLGPUVolumeRayCastMapper::SafeDownCast(mapper);
  if (!gl) return nullptr;
  const auto it = gl->AssembledInputs.find(0);
  return it == gl->AssembledInputs.end() ? nullptr : it->second.Texture.GetPointer();
}
}  // namespace

struct PartialTextureUploader::Target {
  vtkTextureObject* texture = nullptr;
};

PartialTextureUploader::PartialTextureUploader(vtkGPUVolumeRayCastMapper* mapper) : mapper_(mapper) {}

PartialTextureUploader::~PartialTextureUploader() = default;

void PartialTextureUploader::setSource(vtkImageData* image, const std::uint8_t* rgba, const Index3& dims) {
  image_ = image;
  rgba_ = rgba;
  dims_ = dims;
  pending_.clear();
}

void PartialTextureUploader::enqueue(const VoxelBox& box) {
  if (box.empty() || !image_) return;
  pending_.push_back(box);
}

bool PartialTextureUploader::findTarget(Target* target) const {
  vtkVolumeTexture* vt = volumeTexture(mapper_);
  // Loaded at all, from our current buffer, as one block (no streaming partitions).
  if (!vt || vt->UploadTime.GetMTime() == 0 || !image_) return false;
  const auto& parts = vt->GetPartitions();
  if (parts[0] != 1 || parts[1] != 1 || parts[2] != 1) return false;
  vtkDataArray* loaded = vt->GetLoadedScalars();
  vtkDataArray* ours = image_->GetPointData()->GetScalars();
  if (!loaded || loaded != ours || loaded->GetVoidPointer(0) != static_cast<const void*>(rgba_)) return false;
  // A whole re-upload is due anyway (the image changed since VTK's last one): nothing to add.
  if (image_->GetMTime() > vt->UploadTime.GetMTime() || ours->GetMTime() > vt->UploadTime.GetMTime())
    return false;
  vtkVolumeTexture::VolumeBlock* block = vt->GetCurrentBlock();
  vtkTextureObject* tex = block ? block->TextureObject : nullptr;
  if (!tex || tex->GetHandle() == 0 || tex->GetTarget() != GL_TEXTURE_3D || !tex->GetContext()) return false;
  if (int(tex->GetWidth()) != dims_[0] || int(tex->GetHeight()) != dims_[1] ||
      int(tex->GetDepth()) != dims_[2] || tex->GetComponents() != 4)
    return false;
  if (tex->GetFormat(VTK_UNSIGNED_CHAR, 4, false) != GL_RGBA || tex->GetDataType(VTK_UNSIGNED_CHAR) != GL_UNSIGNED_BYTE)
    return false;
  target->texture = tex;
  return true;
}

bool PartialTextureUploader::flush() {
  stats_.lastFlushBytes = 0;
  if (pending_.empty()) return true;
  Target target;
  const bool fullPending = [&] {
    vtkVolumeTexture* vt = volumeTexture(mapper_);
    return !vt || vt->UploadTime.GetMTime() == 0 || (image_ && image_->GetMTime() > vt->UploadTime.GetMTime());
  }();
  if (fullPending && !forceFallback_) {
    // The first upload (or one already requested) has not happened: it will carry these boxes.
    pending_.clear();
    return true;
  }
  if (forceFallback_ || !findTarget(&target)) {
    ++stats_.fallbacks;
    pending_.clear();
    if (image_) image_->GetPointData()->GetScalars()->Modified();
    return false;
  }
  if (pending_.size() > kMaxBoxesPerFlush) {
    VoxelBox all;
    for (const VoxelBox& b : pending_) all.merge(b);
    pending_ = {all};
  }
  for (const VoxelBox& b : pending_) upload(target, b);
  pending_.clear();
  return true;
}

void PartialTextureUploader::upload(const Target& target, const VoxelBox& requested) {
  VoxelBox box = requested;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = std::max(box.lo[a], 0);
    box.hi[a] = std::min(box.hi[a], dims_[a] - 1);
  }
  if (box.empty()) return;
  vtkTextureObject* tex = target.texture;
  vtkOpenGLState* state = tex->GetContext()->GetState();
  tex->Activate();
  // A pixel-unpack buffer left bound would turn our pointer into an offset into it.
  GLint unpackBuffer = 0;
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpackBuffer);
  if (unpackBuffer) glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  // Rows and slices of the box are strided by the whole volume's.
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  state->vtkglPixelStorei(GL_UNPACK_ROW_LENGTH, dims_[0]);
  state->vtkglPixelStorei(GL_UNPACK_IMAGE_HEIGHT, dims_[1]);
  const std::size_t first =
      (std::size_t(box.lo[2]) * dims_[1] + std::size_t(box.lo[1])) * dims_[0] + std::size_t(box.lo[0]);
  const int w = box.hi[0] - box.lo[0] + 1, h = box.hi[1] - box.lo[1] + 1, d = box.hi[2] - box.lo[2] + 1;
  glTexSubImage3D(GL_TEXTURE_3D, 0, box.lo[0], box.lo[1], box.lo[2], w, h, d, GL_RGBA,
                  GL_UNSIGNED_BYTE, rgba_ + first * 4);
  state->vtkglPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  state->vtkglPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  if (unpackBuffer) glBindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(unpackBuffer));
  tex->Deactivate();
  const std::uint64_t bytes = box.voxelCount() * 4;
  ++stats_.partialUploads;
  stats_.partialBytes += bytes;
  stats_.lastFlushBytes += bytes;
}

void PartialTextureUploader::afterRender() {
  vtkVolumeTexture* vt = volumeTexture(mapper_);
  if (!vt) return;
  const std::uint64_t t = vt->UploadTime.GetMTime();
  if (t != 0 && t != lastUploadTime_) {
    ++stats_.fullUploads;
    stats_.fullBytes += std::uint64_t(dims_[0]) * dims_[1] * dims_[2] * 4;
    lastUploadTime_ = t;
  }
}

}  // namespace fivrs
