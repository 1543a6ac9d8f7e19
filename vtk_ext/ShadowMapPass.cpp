#include "ShadowMapPass.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCamera.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkProp.h>
#include <vtk_glew.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>

#include "IsoSurfaceShader.h"
#include "VolumeScene.h"

namespace fivrs {

vtkStandardNewMacro(ShadowMapPass);

ShadowMapPass::ShadowMapPass()
    : delegate_(vtkSmartPointer<vtkRenderStepsPass>::New()), lightCamera_(vtkSmartPointer<vtkCamera>::New()) {}

ShadowMapPass::~ShadowMapPass() {
  if (keyedVolume_ && keyedVolume_->GetPropertyKeys())
    keyedVolume_->GetPropertyKeys()->Remove(vtkOpenGLRenderPass::RenderPasses(), this);
}

void ShadowMapPass::setDelegate(vtkRenderPass* delegate) {
  if (delegate) delegate_ = delegate;
  else delegate_ = vtkSmartPointer<vtkRenderStepsPass>::New();
}

vtkTextureObject* ShadowMapPass::mapTexture() const {
  return map_ ? map_->GetColorAttachmentAsTextureObject(0) : nullptr;
}

bool ShadowMapPass::wanted(const vtkRenderState* s) const {
  if (!scene_ || !scene_->dataset() || scene_->mode() == VolumeScene::Mode::Empty) return false;
  const RenderSettings& r = scene_->settings();
  return r.shadows && r.shadowMethod == ShadowMethod::Map && !s->GetRenderer()->GetSelector();
}

void ShadowMapPass::Render(const vtkRenderState* s) {
  NumberOfRenderedProps = 0;
  vtkRenderer* ren = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  mapReady_ = false;
  lastMapSize_ = 0;
  if (window && scene_) joinVolumeShader(window);
  if (window && wanted(s)) mapReady_ = renderMap(s, window);
  if (mapReady_) lastMapSize_ = mapSize_;
  delegate_->Render(s);
  NumberOfRenderedProps = delegate_->GetNumberOfRenderedProps();
  if (mapReady_) {
    mapTexture()->Deactivate();
    if (vtkTextureObject* depth = map_->GetDepthAttachmentAsTextureObject()) depth->Deactivate();
  }
  mapReady_ = false;
}

// The volume's shader is built with this pass's part from the first render on, and keeps it:
// VTK's ray caster does not expect the passes in a volume's keys to come and go (it keeps
// asking the last one it saw).
void ShadowMapPass::joinVolumeShader(vtkOpenGLRenderWindow* window) {
  if (!dummy_) {
    dummy_ = vtkSmartPointer<vtkTextureObject>::New();
    dummy_->SetContext(window);
    unsigned char white[4] = {255, 255, 255, 255};
    dummy_->Create2DFromRaw(1, 1, 4, VTK_UNSIGNED_CHAR, white);
  }
  vtkVolume* volume = scene_->volume();
  if (keyedVolume_ == volume) return;
  vtkInformation* keys = volume->GetPropertyKeys();
  if (!keys) {
    volume->SetPropertyKeys(vtkSmartPointer<vtkInformation>::New());
    keys = volume->GetPropertyKeys();
  }
  keys->Append(vtkOpenGLRenderPass::RenderPasses(), this);
  keyedVolume_ = volume;
}

bool ShadowMapPass::ensureTargets(vtkOpenGLRenderWindow* window, int size) {
  if (map_ && mapSize_ == size) return true;
  if (map_) map_->ReleaseGraphicsResources(window);
  map_ = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  map_->SetContext(window);
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  // A 32-bit depth buffer like the window's: the ray caster copies the bound depth buffer.
  const bool ok = map_->PopulateFramebuffer(size, size, true, 1, VTK_UNSIGNED_CHAR, true, 32, 0);
  state->PopFramebufferBindings();
  vtkTextureObject* color = ok ? map_->GetColorAttachmentAsTextureObject(0) : nullptr;
  if (!color) {
    map_ = nullptr;
    mapSize_ = 0;
    return false;
  }
  // Packed depth must never be blended between texels: nearest only.
  color->SetMinificationFilter(vtkTextureObject::Nearest);
  color->SetMagnificationFilter(vtkTextureObject::Nearest);
  color->SetWrapS(vtkTextureObject::ClampToEdge);
  color->SetWrapT(vtkTextureObject::ClampToEdge);
  mapSize_ = size;
  return true;
}

void ShadowMapPass::placeLightCamera(vtkCamera* view) {
  const std::array<double, 6> b = scene_->bounds();
  const double c[3] = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
  const double radius =
      std::max(0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4])), 1.0);
  // The key light is fixed in eye coordinates (it travels with the camera): x right, y up, z
  // towards the viewer.
  double d[3], up[3], right[3];
  view->GetDirectionOfProjection(d);
  view->GetViewUp(up);
  vtkMath::Cross(d, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, d, up);
  const std::array<double, 3> l = IsoSurfaceShader::keyLightEye();
  double toLight[3];
  for (int a = 0; a < 3; ++a) toLight[a] = l[0] * right[a] + l[1] * up[a] - l[2] * d[a];
  vtkMath::Normalize(toLight);
  lightCamera_->ParallelProjectionOn();
  lightCamera_->SetFocalPoint(c);
  lightCamera_->SetPosition(c[0] + 2 * radius * toLight[0], c[1] + 2 * radius * toLight[1], c[2] + 2 * radius * toLight[2]);
  lightCamera_->SetViewUp(std::fabs(vtkMath::Dot(up, toLight)) < 0.99 ? up : right);
  lightCamera_->OrthogonalizeViewUp();
  lightCamera_->SetParallelScale(radius);
  lightCamera_->SetClippingRange(0.5 * radius, 3.5 * radius);
  depthRangeMm_ = 4 * radius;
  mapMmPerTexel_ = 2 * radius / std::max(mapSize_, 1);
}

bool ShadowMapPass::renderMap(const vtkRenderState* s, vtkOpenGLRenderWindow* window) {
  vtkRenderer* ren = s->GetRenderer();
  int w = 0, h = 0, x = 0, y = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  const int size = mapSizeFor(w, h);
  const int* windowSize = window->GetActualSize();
  if (size < 32 || windowSize[0] < size || windowSize[1] < size || !ensureTargets(window, size)) return false;
  double viewport[4];
  ren->GetViewport(viewport);
  // The map's size at the window origin (as the HMD pass does for its eyes): VTK's size-dependent
  // code then matches the map's framebuffer exactly.
  ren->SetViewport(0, 0, double(size) / windowSize[0], double(size) / windowSize[1]);
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (w != size || h != size || x != 0 || y != 0) {
    ren->SetViewport(viewport);
    return false;
  }
  vtkCamera* view = ren->GetActiveCamera();
  view->Register(this);
  placeLightCamera(view);
  ren->SetActiveCamera(lightCamera_);
  double background[3], background2[3];
  ren->GetBackground(background);
  ren->GetBackground2(background2);
  const bool gradient = ren->GetGradientBackground();
  ren->SetBackground(1, 1, 1);
  ren->GradientBackgroundOff();
  scene_->setOutput(IsoSurfaceShader::Output::Depth, depthRangeMm_);

  // Opaque props (the drill) occlude too: their depth alone goes into the map's depth buffer
  // first, and the volume's rays, which end at opaque depth, leave "nothing" behind them.
  std::vector<vtkProp*> occluders;
  for (int i = 0; i < s->GetPropArrayCount(); ++i) {
    vtkProp* p = s->GetPropArray()[i];
    if (p && p != scene_->volume() && p->GetVisibility() && !p->IsA("vtkActor2D") && !p->IsA("vtkVolume"))
      occluders.push_back(p);
  }
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  map_->Bind();
  map_->ActivateDrawBuffer(0);
  map_->ActivateReadBuffer(0);
  {
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    vtkOpenGLState::ScopedglViewport viewportSaver(state);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglViewport(0, 0, size, size);
    state->vtkglClearColor(1.f, 1.f, 1.f, 1.f);  // packed depth 1: nothing between the light and infinity
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  const int preserveColor = ren->GetPreserveColorBuffer(), preserveDepth = ren->GetPreserveDepthBuffer();
  ren->PreserveColorBufferOn();  // cleared above; the two renders below add to one map
  ren->PreserveDepthBufferOn();
  if (!occluders.empty()) {
    vtkRenderState occluderState(ren);
    occluderState.SetPropArrayAndCount(occluders.data(), int(occluders.size()));
    occluderState.SetFrameBuffer(map_);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    delegate_->Render(&occluderState);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  vtkProp* props[1] = {scene_->volume()};
  vtkRenderState mapState(ren);
  mapState.SetPropArrayAndCount(props, 1);
  mapState.SetFrameBuffer(map_);
  delegate_->Render(&mapState);
  state->PopFramebufferBindings();
  ren->SetPreserveColorBuffer(preserveColor);
  ren->SetPreserveDepthBuffer(preserveDepth);

  scene_->setOutput(IsoSurfaceShader::Output::Shaded);
  ren->SetBackground(background);
  ren->SetBackground2(background2);
  ren->SetGradientBackground(gradient);
  ren->SetActiveCamera(view);
  ren->SetViewport(viewport);
  updateViewToShadow(view);
  view->UnRegister(this);
  return true;
}

void ShadowMapPass::updateViewToShadow(vtkCamera* view) {
  // eye coordinates of the view -> world -> the light's eye coordinates -> (u, v, packed depth).
  vtkNew<vtkMatrix4x4> eyeToWorld, m;
  eyeToWorld->DeepCopy(view->GetModelViewTransformMatrix());
  eyeToWorld->Invert();
  vtkMatrix4x4::Multiply4x4(lightCamera_->GetModelViewTransformMatrix(), eyeToWorld, m);
  const double s = 0.5 / lightCamera_->GetParallelScale();
  const double toMap[4][4] = {{s, 0, 0, 0.5}, {0, s, 0, 0.5}, {0, 0, -1.0 / depthRangeMm_, 0}, {0, 0, 0, 1}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double v = 0;
      for (int k = 0; k < 4; ++k) v += toMap[r][k] * m->GetElement(k, c);
      viewToShadow_[std::size_t(c * 4 + r)] = float(v);  // column-major
    }
}

bool ShadowMapPass::PreReplaceShaderValues(std::string&, std::string&, std::string& fragmentShader,
                                           vtkAbstractMapper*, vtkProp* prop) {
  if (!scene_ || prop != scene_->volume()) return true;
  const std::string tag = "//VTK::CustomUniforms::Dec";
  const auto at = fragmentShader.find(tag);
  if (at == std::string::npos) return false;
  fragmentShader.insert(at + tag.size(),
                        "\n#define FV_SHADOW_MAP\n"
                        "uniform sampler2D fv_shadowMap;\n"
                        "uniform sampler2D fv_shadowDepth;  // the opaque props' depth (the drill)\n"
                        "uniform vec2 fv_shadowDepthRange;\n"
                        "uniform mat4 fv_viewToShadow;\n"
                        "uniform int fv_shadowMapOn;\n"
                        "uniform vec3 fv_shadowMapParams;  // texel (uv), PCF step (texels), bias (depth)\n");
  return true;
}

bool ShadowMapPass::SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper*, vtkProp* prop,
                                        vtkOpenGLVertexArrayObject*) {
  if (!scene_ || prop != scene_->volume() || !dummy_) return true;
  vtkTextureObject* map = mapReady_ ? mapTexture() : dummy_.Get();
  vtkTextureObject* depth = mapReady_ ? map_->GetDepthAttachmentAsTextureObject() : dummy_.Get();
  if (!depth) depth = dummy_;
  map->Activate();
  depth->Activate();
  program->SetUniformi("fv_shadowMap", map->GetTextureUnit());
  program->SetUniformi("fv_shadowDepth", depth->GetTextureUnit());
  // The depth buffer's [0, 1] is the light camera's clipping range, linearly (orthographic).
  const double* clip = lightCamera_->GetClippingRange();
  const float depthRange[2] = {float(clip[0] / depthRangeMm_), float((clip[1] - clip[0]) / depthRangeMm_)};
  program->SetUniform2f("fv_shadowDepthRange", depthRange);
  program->SetUniformi("fv_shadowMapOn", mapReady_ ? 1 : 0);
  program->SetUniformMatrix4x4("fv_viewToShadow", viewToShadow_.data());
  // PCF: 5x5 taps `step` texels apart, wider with the softness; the bias grows with the kernel's
  // reach so a surface sloped to the light does not shadow itself.
  const double softness = std::clamp(scene_->settings().shadowSoftness, 0.0, 1.0);
  const double step = 0.6 + 1.6 * softness;
  const double voxel = scene_->dataset() ? scene_->dataset()->geometry().spacing[0] : 1.0;
  const double biasMm = 2.0 * voxel + 3.0 * step * mapMmPerTexel_;
  const float params[3] = {float(1.0 / std::max(mapSize_, 1)), float(step), float(biasMm / depthRangeMm_)};
  program->SetUniform3f("fv_shadowMapParams", params);
  return true;
}

void ShadowMapPass::ReleaseGraphicsResources(vtkWindow* w) {
  if (map_) map_->ReleaseGraphicsResources(w);
  map_ = nullptr;
  if (dummy_) dummy_->ReleaseGraphicsResources(w);
  dummy_ = nullptr;
  mapSize_ = 0;
  if (delegate_) delegate_->ReleaseGraphicsResources(w);
}

}  // namespace fivrs
