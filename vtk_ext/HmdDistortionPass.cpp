#include "HmdDistortionPass.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <vtk_glew.h>

#include <vtkCamera.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>

#include "render/LensDistortion.h"
#include "StereoRig.h"
#include "vtk_ext/ShaderSources.h"

namespace fivrs {

vtkStandardNewMacro(HmdDistortionPass);

HmdDistortionPass::HmdDistortionPass() : delegate_(vtkSmartPointer<vtkRenderStepsPass>::New()) {}

void HmdDistortionPass::setDelegate(vtkRenderPass* delegate) {
  if (delegate) delegate_ = delegate;
  else delegate_ = vtkSmartPointer<vtkRenderStepsPass>::New();
}

// The targets and the quad are normally released with the window (ReleaseGraphicsResources);
// destroying the pass only drops its references.
HmdDistortionPass::~HmdDistortionPass() = default;

void HmdDistortionPass::setProfile(const HeadsetProfile& profile) {
  profile_ = profile;
  profileError_ = profile.validate();
  Modified();
}

void HmdDistortionPass::setLensCorrection(bool on) {
  lensCorrection_ = on;
  Modified();
}

unsigned int HmdDistortionPass::eyeFramebuffer(int eye, int* width, int* height) const {
  if (eye < 0 || eye > 1 || !targets_[eye] || !lastError_.empty() || !lensCorrection_) return 0;
  *width = targetSize_[0];
  *height = targetSize_[1];
  return targets_[eye]->GetFBOIndex();
}

vtkCamera* HmdDistortionPass::eyeCamera(int eye) const { return eyeCameras_[eye == 0 ? 0 : 1]; }

HmdDistortionPass::Layout HmdDistortionPass::layout(const HeadsetProfile& p, int width, int height) {
  Layout l;
  const int half = width / 2;
  if (half < 2 || height < 2) return l;
  // The largest rectangle of the panel's aspect in each half, centred (letterboxed).
  const double aspect = p.eyeAspect();
  if (double(half) / height > aspect) {
    l.eyeHeight = height;
    l.eyeWidth = std::clamp(int(std::lround(height * aspect)), 1, half);
  } else {
    l.eyeWidth = half;
    l.eyeHeight = std::clamp(int(std::lround(half / aspect)), 1, height);
  }
  l.eyeX[0] = (half - l.eyeWidth) / 2;
  l.eyeX[1] = width - half + (half - l.eyeWidth) / 2;
  l.eyeY = (height - l.eyeHeight) / 2;
  l.textureWidth = std::max(1, int(std::lround(l.eyeWidth * p.renderScale)));
  l.textureHeight = std::max(1, int(std::lround(l.eyeHeight * p.renderScale)));
  l.valid = true;
  return l;
}

void HmdDistortionPass::fail(const std::string& why) {
  // Once per distinct failure: a broken setup would otherwise print every frame.
  if (why != lastError_) vtkErrorMacro(<< why);
  lastError_ = why;
}

void HmdDistortionPass::renderPlain(const vtkRenderState* s) {
  delegate_->Render(s);
  NumberOfRenderedProps += delegate_->GetNumberOfRenderedProps();
}

void HmdDistortionPass::Render(const vtkRenderState* s) {
  NumberOfRenderedProps = 0;
  vtkRenderer* ren = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  // Picking (hardware selection) and nesting inside another pass's framebuffer see the mono view.
  if (!window || ren->GetSelector() || s->GetFrameBuffer()) {
    renderPlain(s);
    return;
  }
  if (!profileError_.empty()) {
    fail("HMD output: headset profile '" + profile_.name + "': " + profileError_ + "; showing the mono view");
    renderPlain(s);
    return;
  }
  int area[4];  // x, y, width, height of the renderer in the window
  ren->GetTiledSizeAndOrigin(&area[2], &area[3], &area[0], &area[1]);
  const Layout l = layout(profile_, area[2], area[3]);
  if (!l.valid) {
    std::ostringstream why;
    why << "HMD output: the " << area[2] << "x" << area[3]
        << " view is too small for two eye images; showing the mono view";
    fail(why.str());
    renderPlain(s);
    return;
  }
  if (!lensCorrection_) {
    renderSideBySide(s, l, area);
    lastError_.clear();
    return;
  }
  if (!ensureShader(window) || !ensureTargets(window, l.textureWidth, l.textureHeight) || !renderEyes(s, l)) {
    renderPlain(s);
    return;
  }
  composite(window, l, area);
  lastError_.clear();
}

bool HmdDistortionPass::renderEyes(const vtkRenderState* s, const Layout& l) {
  vtkRenderer* ren = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  double viewport[4];
  ren->GetViewport(viewport);
  const int* windowSize = window->GetActualSize();
  // The eye image's size at the window origin (see the header): VTK's size-dependent code then
  // matches the eye framebuffer exactly.
  ren->SetViewport(0, 0, double(l.textureWidth) / windowSize[0], double(l.textureHeight) / windowSize[1]);
  int w = 0, h = 0, x = 0, y = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (w != l.textureWidth || h != l.textureHeight || x != 0 || y != 0) {
    ren->SetViewport(viewport);
    std::ostringstream why;
    why << "HMD output: the renderer cannot be sized to the " << l.textureWidth << "x" << l.textureHeight
        << " eye image (got " << w << "x" << h << " at " << x << "," << y << "); showing the mono view";
    fail(why.str());
    return false;
  }
  vtkCamera* head = ren->GetActiveCamera();
  head->Register(this);
  for (int eye = 0; eye < 2; ++eye) {
    StereoRig::apply(StereoRig::eyeView(head, profile_, eye, profile_.eyeAspect()), eyeCameras_[eye]);
    ren->SetActiveCamera(eyeCameras_[eye]);
    vtkRenderState eyeState(ren);
    eyeState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
    eyeState.SetFrameBuffer(targets_[eye]);
    state->PushFramebufferBindings();
    targets_[eye]->Bind();
    targets_[eye]->ActivateDrawBuffer(0);
    targets_[eye]->ActivateReadBuffer(0);  // the ray caster copies depth from the bound framebuffer
    delegate_->Render(&eyeState);
    NumberOfRenderedProps += delegate_->GetNumberOfRenderedProps();
    state->PopFramebufferBindings();
  }
  ren->SetActiveCamera(head);
  head->UnRegister(this);
  ren->SetViewport(viewport);
  return true;
}

void HmdDistortionPass::renderSideBySide(const vtkRenderState* s, const Layout& l, const int area[4]) {
  vtkRenderer* ren = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  clearArea(window, area);
  double viewport[4];
  ren->GetViewport(viewport);
  const int* size = window->GetActualSize();
  vtkCamera* head = ren->GetActiveCamera();
  head->Register(this);
  for (int eye = 0; eye < 2; ++eye) {
    // Each eye's panel rectangle in the window: VTK renders into it directly.
    const double x0 = area[0] + l.eyeX[eye], y0 = area[1] + l.eyeY;
    ren->SetViewport(x0 / size[0], y0 / size[1], (x0 + l.eyeWidth) / size[0], (y0 + l.eyeHeight) / size[1]);
    StereoRig::apply(StereoRig::eyeView(head, profile_, eye, profile_.eyeAspect()), eyeCameras_[eye]);
    ren->SetActiveCamera(eyeCameras_[eye]);
    renderPlain(s);
  }
  ren->SetActiveCamera(head);
  head->UnRegister(this);
  ren->SetViewport(viewport);
}

void HmdDistortionPass::clearArea(vtkOpenGLRenderWindow* window, const int area[4]) {
  // Black around and between the eye images (the lens edges and any letterbox).
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglClearColor clearColor(state);
  state->vtkglViewport(area[0], area[1], area[2], area[3]);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(area[0], area[1], area[2], area[3]);
  state->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

bool HmdDistortionPass::ensureShader(vtkOpenGLRenderWindow* window) {
  if (!quad_) quad_ = std::make_unique<vtkOpenGLQuadHelper>(window, nullptr, shaders::hmd_distortion, "");
  else window->GetShaderCache()->ReadyShaderProgram(quad_->Program);
  if (!quad_->Program || !quad_->Program->GetCompiled()) {
    fail(std::string("HMD output: the lens distortion shader did not build (") +
         (quad_->Program ? quad_->Program->GetError() : "no program") + "); showing the mono view");
    quad_.reset();
    return false;
  }
  return true;
}

bool HmdDistortionPass::ensureTargets(vtkOpenGLRenderWindow* window, int width, int height) {
  if (targets_[0] && targets_[1] && targetSize_[0] == width && targetSize_[1] == height) return true;
  releaseTargets(window);
  vtkOpenGLState* state = window->GetState();
  for (auto& target : targets_) {
    target = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    target->SetContext(window);
    state->PushFramebufferBindings();
    // RGBA8 colour as a texture (the composite samples it) and a 32-bit depth buffer like the
    // window's own: the GPU ray caster copies the bound depth buffer into its own depth texture
    // (glCopyTexSubImage2D), and with a 24-bit one here that copy fails on Mesa and every ray
    // ends at once (the volume vanished from the eye images while polydata still showed).
    const bool ok = target->PopulateFramebuffer(width, height, true, 1, VTK_UNSIGNED_CHAR, true, 32, 0);
    state->PopFramebufferBindings();
    vtkTextureObject* color = ok ? target->GetColorAttachmentAsTextureObject(0) : nullptr;
    if (!color) {
      GLint maxSize = 0;
      glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
      std::ostringstream why;
      why << "HMD output: cannot create the " << width << "x" << height
          << " eye framebuffer (OpenGL maximum texture size " << maxSize
          << "); lower render_scale in the headset profile or the window size; showing the mono view";
      releaseTargets(window);
      fail(why.str());
      return false;
    }
    color->SetMinificationFilter(vtkTextureObject::Linear);
    color->SetMagnificationFilter(vtkTextureObject::Linear);
    color->SetWrapS(vtkTextureObject::ClampToEdge);
    color->SetWrapT(vtkTextureObject::ClampToEdge);
  }
  targetSize_[0] = width;
  targetSize_[1] = height;
  return true;
}

void HmdDistortionPass::composite(vtkOpenGLRenderWindow* window, const Layout& l, const int area[4]) {
  clearArea(window, area);
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);

  const LensDistortion lens(profile_);
  vtkShaderProgram* program = quad_->Program;
  window->GetShaderCache()->ReadyShaderProgram(program);
  const Vec2 panel = lens.panelMm();
  const float panelMm[2] = {float(panel[0]), float(panel[1])};
  const std::array<float, 4> coeffs = lens.coefficients();
  const float chroma[3] = {float(lens.chroma()[0]), float(lens.chroma()[1]), float(lens.chroma()[2])};
  program->SetUniform2f("panelMm", panelMm);
  program->SetUniformf("warpRadiusMm", float(lens.warpRadiusMm()));
  program->SetUniform4f("coeffs", coeffs.data());
  program->SetUniformi("model", lens.modelIndex());
  program->SetUniform3f("chroma", chroma);
  for (int eye = 0; eye < 2; ++eye) {
    const Vec2 c = lens.lensCenterMm(eye);
    const float centre[2] = {float(c[0]), float(c[1])};
    program->SetUniform2f("lensCenterMm", centre);
    vtkTextureObject* image = targets_[eye]->GetColorAttachmentAsTextureObject(0);
    image->Activate();
    program->SetUniformi("source", image->GetTextureUnit());
    const int x = area[0] + l.eyeX[eye], y = area[1] + l.eyeY;
    state->vtkglViewport(x, y, l.eyeWidth, l.eyeHeight);
    state->vtkglScissor(x, y, l.eyeWidth, l.eyeHeight);
    quad_->Render();
    image->Deactivate();
  }
}

void HmdDistortionPass::releaseTargets(vtkWindow* w) {
  for (auto& target : targets_) {
    if (!target) continue;
    target->ReleaseGraphicsResources(w);
    target = nullptr;
  }
  targetSize_[0] = targetSize_[1] = 0;
}

void HmdDistortionPass::ReleaseGraphicsResources(vtkWindow* w) {
  releaseTargets(w);
  if (quad_) {
    quad_->ReleaseGraphicsResources(w);
    quad_.reset();
  }
  delegate_->ReleaseGraphicsResources(w);
}

}  // namespace fivrs
