#include "LabelVolumeRenderer.h"

#include <algorithm>
#include <limits>

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

namespace fivrs {

namespace {

// Labels are exact integers in the texture (nearest sampling), so each label owns the interval
// (v - 0.5, v + 0.5). Ending each step kEps short of the half-way points keeps neighbouring labels
// from blending in the lookup table; kEps also bounds the table width VTK picks (range / 2kEps).
constexpr double kEps = 0.05;
constexpr int kMaxLabel = 255;

int vtkScalarType(ScalarType t) {
  switch (t) {
    case ScalarType::UInt8: return VTK_UNSIGNED_CHAR;
    case ScalarType::Int8: return VTK_SIGNED_CHAR;
    case ScalarType::UInt16: return VTK_UNSIGNED_SHORT;
    case ScalarType::Int16: return VTK_SHORT;
    case ScalarType::UInt32: return VTK_UNSIGNED_INT;
    case ScalarType::Int32: return VTK_INT;
    case ScalarType::Float32: return VTK_FLOAT;
    case ScalarType::Float64: return VTK_DOUBLE;
  }
  return VTK_UNSIGNED_CHAR;
}

// Wraps a Volume's voxels without copying. The const_cast is safe: rendering only reads scalars,
// and save = 1 tells VTK the buffer is not its to free.
vtkSmartPointer<vtkDataArray> wrapVoxels(const Volume& v) {
  auto array = vtkSmartPointer<vtkDataArray>::Take(
      vtkDataArray::CreateDataArray(vtkScalarType(v.scalarType())));
  array->SetNumberOfComponents(1);
  array->SetVoidArray(const_cast<uint8_t*>(v.bytes().data()),
                      static_cast<vtkIdType>(v.voxelCount()), 1);
  array->SetName("voxels");
  return array;
}

}  // namespace

LabelVolumeRenderer::LabelVolumeRenderer()
    : mapper_(vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New()),
      property_(vtkSmartPointer<vtkVolumeProperty>::New()),
      color_(vtkSmartPointer<vtkColorTransferFunction>::New()),
      opacity_(vtkSmartPointer<vtkPiecewiseFunction>::New()),
      volume_(vtkSmartPointer<vtkVolume>::New()) {
  mapper_->SetBlendModeToComposite();
  // Fixed steps: interactive auto-adjustment would make frames (and baseline images) depend on
  // how fast the previous frame was.
  mapper_->SetAutoAdjustSampleDistances(0);
  mapper_->SetLockSampleDistanceToInputSpacing(0);
  mapper_->SetUseJittering(0);
  color_->SetColorSpaceToRGB();
  property_->SetColor(color_);
  property_->SetScalarOpacity(opacity_);
  property_->ShadeOn();
  property_->SetAmbient(0.3);
  property_->SetDiffuse(0.7);
  property_->SetSpecular(0.2);
  property_->SetSpecularPower(10.0);
  volume_->SetMapper(mapper_);
  volume_->SetProperty(property_);
  volume_->SetVisibility(0);
  volume_->PickableOff();
}

LabelVolumeRenderer::LabelVolumeRenderer(std::shared_ptr<const Dataset> dataset)
    : LabelVolumeRenderer() {
  setDataset(std::move(dataset));
}

LabelVolumeRenderer::~LabelVolumeRenderer() {
  // The prop may outlive this object inside a renderer: hide it and drop its pointer into the
  // Dataset's buffers, which this object alone kept alive.
  volume_->SetVisibility(0);
  mapper_->RemoveAllInputs();
}

vtkVolume* LabelVolumeRenderer::volume() const { return volume_; }

void LabelVolumeRenderer::setDataset(std::shared_ptr<const Dataset> dataset) {
  dataset_ = std::move(dataset);
  mapper_->RemoveAllInputs();
  image_ = nullptr;
  mode_ = Mode::Empty;
  if (!dataset_ || !dataset_->image || dataset_->image->voxelCount() == 0) {
    volume_->SetVisibility(0);
    return;
  }

  // Multi-layer segmentations (overlapping segments) show layer 0 only for now: the ray caster
  // takes one scalar field per volume, and most segmentations have a single layer.
  const bool labels = dataset_->hasSegments() && dataset_->segmentation->layerCount() > 0 &&
                      dataset_->segmentation->layer(0).voxelCount() > 0;
  const Volume& source = labels ? dataset_->segmentation->layer(0) : *dataset_->image;
  mode_ = labels ? Mode::Labels : Mode::Image;

  image_ = vtkSmartPointer<vtkImageData>::New();
  applyGeometry(source.geometry());
  image_->GetPointData()->SetScalars(wrapVoxels(source));
  mapper_->SetInputData(image_);

  if (labels) {
    // Nearest: interpolating label values would invent labels at every boundary (1|3 -> 2).
    property_->SetInterpolationTypeToNearest();
    buildLabelFunctions();
  } else {
    property_->SetInterpolationTypeToLinear();
    buildBoneFunctions();
  }
  setSampleDistance(customSampleDistance_ ? sampleDistance_ : 0.0);
  volume_->SetVisibility(1);
}

void LabelVolumeRenderer::applyGeometry(const ImageGeometry& g) {
  image_->SetDimensions(g.dims[0], g.dims[1], g.dims[2]);
  image_->SetSpacing(g.spacing[0], g.spacing[1], g.spacing[2]);
  image_->SetOrigin(g.origin[0], g.origin[1], g.origin[2]);
  // LPS mm are VTK world coordinates. world = origin + D * (spacing * ijk); the image data
  // already applies origin + spacing * ijk, so the prop matrix rotates about the origin:
  // M = [D | origin - D * origin]. (UserMatrix rather than vtkImageData's direction matrix,
  // which not every 9.1 code path honours.)
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r) {
    double t = g.origin[r];
    for (int c = 0; c < 3; ++c) {
      m->SetElement(r, c, g.direction[r * 3 + c]);
      t -= g.direction[r * 3 + c] * g.origin[c];
    }
    m->SetElement(r, 3, t);
  }
  volume_->SetUserMatrix(m);
}

void LabelVolumeRenderer::updateSegmentAppearance() {
  if (mode_ == Mode::Labels) buildLabelFunctions();
}

void LabelVolumeRenderer::buildLabelFunctions() {
  // First segment of layer 0 per label value; labels without a segment stay transparent.
  std::array<const Segment*, kMaxLabel + 1> byLabel{};
  for (const Segment& s : dataset_->segmentation->segments())
    if (s.layer == 0 && s.labelValue > 0 && s.labelValue <= kMaxLabel && !byLabel[s.labelValue])
      byLabel[s.labelValue] = &s;

  color_->RemoveAllPoints();
  opacity_->RemoveAllPoints();
  // One flat step per label value, all 256 of them, so an unnamed label between two named ones
  // is an explicit 0 rather than an interpolation of its neighbours.
  for (int v = 0; v <= kMaxLabel; ++v) {
    const Segment* s = byLabel[v];
    const Color c = s ? s->color : Color{0, 0, 0};
    const double a = (s && s->visible3D) ? std::clamp(s->opacity, 0.0, 1.0) : 0.0;
    const double lo = v == 0 ? 0.0 : v - 0.5 + kEps;
    const double hi = v == kMaxLabel ? v : v + 0.5 - kEps;
    color_->AddRGBPoint(lo, c.r, c.g, c.b);
    color_->AddRGBPoint(hi, c.r, c.g, c.b);
    opacity_->AddPoint(lo, a);
    opacity_->AddPoint(hi, a);
  }
  // Opacity per voxel rather than per millimetre, so a segment's look does not depend on spacing.
  const auto& sp = dataset_->segmentation->geometry().spacing;
  property_->SetScalarOpacityUnitDistance(std::max(1e-3, std::min({sp[0], sp[1], sp[2]})));
}

void LabelVolumeRenderer::buildBoneFunctions() {
  color_->RemoveAllPoints();
  opacity_->RemoveAllPoints();
  // Bone preset: soft tissue and air transparent, cortical bone (HU > ~300) opaque ivory.
  color_->AddRGBPoint(-1024.0, 0.55, 0.25, 0.15);
  color_->AddRGBPoint(250.0, 0.90, 0.82, 0.68);
  color_->AddRGBPoint(1000.0, 1.00, 0.98, 0.92);
  color_->AddRGBPoint(3071.0, 1.00, 1.00, 1.00);
  opacity_->AddPoint(-1024.0, 0.0);
  opacity_->AddPoint(250.0, 0.0);
  opacity_->AddPoint(350.0, 1.0);
  opacity_->AddPoint(3071.0, 1.0);
  const auto& sp = dataset_->image->geometry().spacing;
  property_->SetScalarOpacityUnitDistance(std::max(1e-3, std::min({sp[0], sp[1], sp[2]})));
}

void LabelVolumeRenderer::setSampleDistance(double mm) {
  customSampleDistance_ = mm > 0.0;
  if (customSampleDistance_) {
    sampleDistance_ = mm;
  } else if (dataset_ && dataset_->image) {
    const auto& sp = dataset_->image->geometry().spacing;
    sampleDistance_ = 0.5 * std::min({sp[0], sp[1], sp[2]});
  } else {
    sampleDistance_ = 0.5;
  }
  mapper_->SetSampleDistance(static_cast<float>(sampleDistance_));
}

std::array<double, 6> LabelVolumeRenderer::bounds() const {
  if (mode_ == Mode::Empty) return {0, -1, 0, -1, 0, -1};
  std::array<double, 6> b{};
  volume_->GetBounds(b.data());  // vtkProp3D applies the UserMatrix
  return b;
}

}  // namespace fivrs
