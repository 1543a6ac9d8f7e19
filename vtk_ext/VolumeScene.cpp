#include "VolumeScene.h"

#include "ShadowMapPass.h"

#include <algorithm>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include "render/CtPresets.h"

namespace fivrs {

VolumeScene::VolumeScene()
    : mapper_(vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New()),
      property_(vtkSmartPointer<vtkVolumeProperty>::New()),
      opacity_(vtkSmartPointer<vtkPiecewiseFunction>::New()),
      volume_(vtkSmartPointer<vtkVolume>::New()),
      uploader_(std::make_unique<PartialTextureUploader>(mapper_)),
      shader_(volume_) {
  mapper_->SetBlendModeToComposite();
  // Fixed steps: interactive auto-adjustment would make frames (and baselines) depend on how
  // fast the previous frame was; no jitter, so frames are reproducible.
  mapper_->SetAutoAdjustSampleDistances(0);
  mapper_->SetLockSampleDistanceToInputSpacing(0);
  mapper_->SetUseJittering(0);
  // The four channels are one RGBA texel to VTK; the shader gives each its meaning. Lighting is
  // the shader's own, so VTK computes no gradients.
  property_->SetIndependentComponents(0);
  property_->SetInterpolationTypeToLinear();
  property_->ShadeOff();
  opacity_->AddPoint(0.0, 1.0);
  opacity_->AddPoint(255.0, 1.0);
  property_->SetScalarOpacity(opacity_);
  volume_->SetMapper(mapper_);
  volume_->SetProperty(property_);
  volume_->SetVisibility(0);
  volume_->PickableOff();
  IsoSurfaceShader::install(volume_);
  auto pass = vtkSmartPointer<ShadowMapPass>::New();
  pass->setScene(this);
  shadowPass_ = pass;
  // Partial uploads need the GL context, which is current while the mapper renders.
  startTag_ = mapper_->AddObserver(vtkCommand::VolumeMapperRenderStartEvent, this, &VolumeScene::onRenderStart);
  endTag_ = mapper_->AddObserver(vtkCommand::VolumeMapperRenderEndEvent, this, &VolumeScene::onRenderEnd);
  applyShaderState();
}

VolumeScene::~VolumeScene() {
  mapper_->RemoveObserver(startTag_);
  mapper_->RemoveObserver(endTag_);
  // The prop may outlive this object inside a renderer: hide it and drop its pointer into our
  // buffer.
  volume_->SetVisibility(0);
  mapper_->RemoveAllInputs();
}

vtkVolume* VolumeScene::volume() const { return volume_; }
vtkGPUVolumeRayCastMapper* VolumeScene::mapper() const { return mapper_; }
vtkRenderPass* VolumeScene::shadowPass() const { return shadowPass_; }

bool VolumeScene::hasLabels() const {
  return dataset_ && dataset_->hasSegments() && dataset_->segmentation->layerCount() > 0 &&
         dataset_->segmentation->layer(0).geometry().dims == dataset_->geometry().dims;
}

VolumeScene::Mode VolumeScene::resolveMode(RenderMode requested) const {
  if (!dataset_ || !dataset_->image || dataset_->image->voxelCount() == 0) return Mode::Empty;
  const bool labels = hasLabels(), intensity = hasIntensity_;
  switch (requested) {
    case RenderMode::Labels: return labels ? Mode::Labels : intensity ? Mode::Dvr : Mode::Empty;
    case RenderMode::LabelsOverCt:
      return labels && intensity ? Mode::LabelsOverCt : labels ? Mode::Labels : Mode::Dvr;
    case RenderMode::Dvr: return intensity ? Mode::Dvr : labels ? Mode::Labels : Mode::Empty;
  }
  return Mode::Empty;
}

SurfaceFieldBuilder::Options VolumeScene::fieldOptions() const {
  SurfaceFieldBuilder::Options o;
  if (!dataset_) return o;
  const Mode m = resolveMode(settings_.mode);
  o.source = m == Mode::Dvr ? SurfaceFieldBuilder::FieldSource::Occupancy
                            : SurfaceFieldBuilder::FieldSource::Labels;
  // The blurred channel serves the fast method only; FIVRS's own method blurs in the shader.
  if (m != Mode::Dvr && settings_.smoothingMethod == SmoothingMethod::Fast)
    o.smoothingN = settings_.effectiveSmoothingN();
  o.labelInField = SurfaceFieldBuilder::segmentLabels(*dataset_);
  return o;
}

void VolumeScene::setDataset(std::shared_ptr<const Dataset> dataset) {
  mapper_->RemoveAllInputs();
  image_ = nullptr;
  uploader_->setSource(nullptr, nullptr, {0, 0, 0});
  dataset_ = std::move(dataset);
  field_.clear();
  hasIntensity_ = dataset_ && SurfaceFieldBuilder::hasIntensityImage(*dataset_);
  mode_ = resolveMode(settings_.mode);
  if (mode_ != Mode::Empty) field_.build(dataset_, fieldOptions());
  packedSegments_ = segmentKeys();
  if (mode_ == Mode::Empty) {
    field_.clear();
    volume_->SetVisibility(0);
    applyShaderState();
    return;
  }
  const ImageGeometry& g = dataset_->geometry();
  image_ = vtkSmartPointer<vtkImageData>::New();
  image_->SetDimensions(g.dims[0], g.dims[1], g.dims[2]);
  image_->SetSpacing(g.spacing[0], g.spacing[1], g.spacing[2]);
  image_->SetOrigin(g.origin[0], g.origin[1], g.origin[2]);
  // Zero copy: VTK's array wraps the builder's buffer (save = 1: not VTK's to free), so the
  // partial uploads and VTK's own full uploads read the same bytes.
  auto scalars = vtkSmartPointer<vtkUnsignedCharArray>::New();
  scalars->SetNumberOfComponents(SurfaceFieldBuilder::kComponents);
  scalars->SetArray(field_.mutableData(), static_cast<vtkIdType>(field_.data().size()), 1);
  scalars->SetName("fivrs-packed");
  image_->GetPointData()->SetScalars(scalars);
  applyGeometry(g);
  mapper_->SetInputData(image_);
  uploader_->setSource(image_, field_.data().data(), g.dims);
  applyShaderState();
  volume_->SetVisibility(1);
}

void VolumeScene::applyGeometry(const ImageGeometry& g) {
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

void VolumeScene::setSettings(const RenderSettings& s) {
  settings_ = s;
  if (!field_.empty()) {
    mode_ = resolveMode(settings_.mode);
    // Mode and smoothing method/N change the packed channels: repack, upload as one box.
    uploader_->enqueue(field_.setOptions(fieldOptions()));
  }
  applyShaderState();
}

void VolumeScene::applyShaderState() {
  shader_.setMode(mode_ == Mode::Dvr ? IsoSurfaceShader::Mode::Dvr
                  : mode_ == Mode::LabelsOverCt ? IsoSurfaceShader::Mode::LabelsOverCt
                                                : IsoSurfaceShader::Mode::Labels);
  shader_.setAppearance(settings_);
  updateSegmentAppearance();
  const Index3 dims = field_.empty() ? Index3{2, 2, 2} : field_.dims();
  shader_.setCrop(settings_.cropEnabled, settings_.crop, dims);
  double unit = 1.0;
  if (dataset_ && dataset_->image) {
    const auto& sp = dataset_->geometry().spacing;
    unit = std::max(1e-3, std::min({sp[0], sp[1], sp[2]}));
  }
  shader_.setTransfer(effectiveTransfer(settings_), field_.intensityLo(), field_.intensityHi(), unit,
                      mode_ == Mode::LabelsOverCt ? settings_.ctOverlayOpacity : 1.0);
  shader_.setTool(tool_);
  mapper_->SetSampleDistance(static_cast<float>(sampleDistance()));
  volume_->Modified();  // new uniform values: make the next render pick them up
}

std::vector<std::pair<int, int>> VolumeScene::segmentKeys() const {
  std::vector<std::pair<int, int>> keys;
  if (dataset_ && dataset_->segmentation)
    for (const Segment& s : dataset_->segmentation->segments()) keys.emplace_back(s.layer, s.labelValue);
  return keys;
}

void VolumeScene::updateSegmentAppearance() {
  shader_.setSegments(dataset_ && dataset_->segmentation ? dataset_->segmentation->segments()
                                                         : std::vector<Segment>{});
  // Segments added, removed or moved change the render indices the volume holds: repack it.
  if (!field_.empty() && segmentKeys() != packedSegments_) {
    packedSegments_ = segmentKeys();
    const VoxelBox changed = field_.setOptions(fieldOptions());
    uploader_->enqueue(changed.empty() ? field_.update(field_.wholeBox()) : changed);
  }
  volume_->Modified();
}

void VolumeScene::updateVoxels(const VoxelBox& box) {
  if (field_.empty()) return;
  uploader_->enqueue(field_.update(box));
  volume_->Modified();
}

void VolumeScene::setToolShadow(const ToolShadow& tool) {
  tool_ = tool;
  shader_.setTool(tool_);
  volume_->Modified();
}

double VolumeScene::sampleDistance() const {
  if (settings_.sampleDistance > 0.0) return settings_.sampleDistance;
  if (!dataset_ || !dataset_->image) return 0.5;
  const auto& sp = dataset_->geometry().spacing;
  return 0.5 * std::min({sp[0], sp[1], sp[2]});
}

std::array<double, 6> VolumeScene::bounds() const {
  if (mode_ == Mode::Empty) return {0, -1, 0, -1, 0, -1};
  std::array<double, 6> b{};
  volume_->GetBounds(b.data());  // vtkProp3D applies the UserMatrix
  return b;
}

void VolumeScene::flushUploads() { uploader_->flush(); }

void VolumeScene::onRenderStart(vtkObject*, unsigned long, void*) { uploader_->flush(); }
void VolumeScene::onRenderEnd(vtkObject*, unsigned long, void*) { uploader_->afterRender(); }

void VolumeScene::resetCamera(vtkRenderer* renderer) const {
  std::array<double, 6> b = bounds();
  if (b[0] > b[1]) b = {-50, 50, -50, 50, -50, 50};
  const double c[3] = {(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1] - 1.0, c[2]);  // anterior is -y in LPS
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30.0);
  renderer->ResetCamera(b.data());  // keeps the direction, fits the bounding sphere
}

void VolumeScene::applyBackground(vtkRenderer* renderer, Background background) {
  renderer->SetGradientBackground(background == Background::Gradient);
  switch (background) {
    case Background::Gradient:
      // 3D Slicer-like dark blue-grey, darker at the bottom.
      renderer->SetBackground(0.10, 0.11, 0.15);
      renderer->SetBackground2(0.33, 0.36, 0.45);
      break;
    case Background::Black: renderer->SetBackground(0, 0, 0); break;
    case Background::Grey: renderer->SetBackground(0.32, 0.34, 0.36); break;
    case Background::White: renderer->SetBackground(1, 1, 1); break;
  }
}

}  // namespace fivrs
