#include "IsoSurfaceShader.h"

#include <algorithm>
#include <cmath>

#include <vtkShaderProperty.h>
#include <vtkUniforms.h>
#include <vtkVolume.h>

#include "render/CtPresets.h"
#include "render/SurfaceFieldBuilder.h"
#include "render/Lightmap.h"
#include "vtk_ext/ShaderSources.h"

namespace fivrs {

namespace {
vtkUniforms* uniforms(vtkVolume* v) { return v->GetShaderProperty()->GetFragmentCustomUniforms(); }

void set3(vtkUniforms* u, const char* name, double x, double y, double z) {
  const float v[3] = {float(x), float(y), float(z)};
  u->SetUniform3f(name, v);
}
}  // namespace

void IsoSurfaceShader::install(vtkVolume* volume) {
  vtkShaderProperty* sp = volume->GetShaderProperty();
  sp->ClearAllFragmentShaderReplacements();
  // Declarations go after all of VTK's (the Picking tag is the last one before the helpers), and
  // keep the tag so VTK still fills it in for its picking passes.
  sp->AddFragmentShaderReplacement(
      "//VTK::Picking::Dec", true,
      std::string("//VTK::Picking::Dec\n") + shaders::volume_dec + shaders::volume_march, false);
  sp->AddFragmentShaderReplacement("//VTK::Shading::Init", true,
                                   std::string("//VTK::Shading::Init\n") + shaders::volume_init, false);
  // Our sampling replaces VTK's compositing entirely (its termination test still applies).
  sp->AddFragmentShaderReplacement("//VTK::Shading::Impl", true, shaders::volume_impl, false);

  // Every uniform the GLSL reads must exist before the first compile: VTK declares exactly the
  // custom uniforms that are set.
  IsoSurfaceShader s(volume);
  s.setSegments({});
  s.setMode(Mode::Labels);
  s.setAppearance(RenderSettings{});
  s.setCrop(false, {0, 1, 0, 1, 0, 1}, {2, 2, 2});
  s.setTransfer(effectiveTransfer(RenderSettings{}), -1024, 3071, 1.0, 0.35);
  s.setTool(ToolShadow{});
  s.setOutput(Output::Shaded);
}

std::array<double, 3> IsoSurfaceShader::keyLightEye() {
  // Above and to the left of the viewer: it travels with the camera (what users expect of a
  // headlight) but off its axis, so shadows show.
  const double l[3] = {-0.50, 0.58, 0.58};
  const double n = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  return {l[0] / n, l[1] / n, l[2] / n};
}

void IsoSurfaceShader::setOutput(Output output, double depthRangeMm) {
  vtkUniforms* u = uniforms(volume_);
  u->SetUniformi("fv_output", int(output));
  u->SetUniformf("fv_depthRange", float(std::max(depthRangeMm, 1.0)));
}

void IsoSurfaceShader::setSegments(const std::vector<Segment>& segments) {
  // Indexed by render index (SurfaceFieldBuilder.h): every segment of every layer has its own.
  float colors[256][4] = {};
  perLabelPath_ = false;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const int r = SurfaceFieldBuilder::renderIndex(i);
    if (r == 0 || s.labelValue <= 0 || s.labelValue > 255) continue;
    const double a = s.visible3D ? std::clamp(s.opacity, 0.0, 1.0) : 0.0;
    float* c = colors[r];
    c[0] = float(s.color.r), c[1] = float(s.color.g), c[2] = float(s.color.b), c[3] = float(a);
    // The packed field holds every segment, opaque: anything else needs the per-label path.
    if (a < 1.0) perLabelPath_ = true;
  }
  vtkUniforms* u = uniforms(volume_);
  u->SetUniform4fv("fv_labelColor", 256, colors);
  u->SetUniformi("fv_complex", perLabelPath_ ? 1 : 0);
}

void IsoSurfaceShader::setMode(Mode mode) { uniforms(volume_)->SetUniformi("fv_mode", int(mode)); }

void IsoSurfaceShader::setAppearance(const RenderSettings& s) {
  vtkUniforms* u = uniforms(volume_);
  u->SetUniformi("fv_smoothN", s.effectiveSmoothingN());
  u->SetUniformi("fv_smoothMethod", s.smoothingMethod == SmoothingMethod::Fast ? 1 : 0);
  u->SetUniformi("fv_shadows", s.shadows ? 1 : 0);
  u->SetUniformf("fv_shadowSoftness", float(std::clamp(s.shadowSoftness, 0.0, 1.0)));
  u->SetUniformi("fv_lighting", int(s.lighting));
  float sh[9][3];
  const auto& coefficients = Lightmap::irradianceSh();
  for (int k = 0; k < 9; ++k)
    for (int c = 0; c < 3; ++c) sh[k][c] = float(coefficients[k][c]);
  u->SetUniform3fv("fv_lightmapSh", 9, sh);
  const std::array<double, 3> l = keyLightEye();
  set3(u, "fv_lightDir", l[0], l[1], l[2]);
  const float material[4] = {0.22f, 0.72f, 0.25f, 24.0f};  // ambient, diffuse, specular, power
  u->SetUniform4f("fv_material", material);
}

void IsoSurfaceShader::setCrop(bool enabled, const std::array<double, 6>& f, const Index3& dims) {
  // Fractions of the point extent -> VTK's point-adjusted texture coordinates, (x + 0.5) / n.
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const double n = std::max(dims[a], 1);
    double f0 = enabled ? std::clamp(f[2 * a], 0.0, 1.0) : 0.0;
    double f1 = enabled ? std::clamp(f[2 * a + 1], 0.0, 1.0) : 1.0;
    if (f1 < f0) std::swap(f0, f1);
    lo[a] = (f0 * (n - 1) + 0.5) / n;
    hi[a] = (f1 * (n - 1) + 0.5) / n;
  }
  vtkUniforms* u = uniforms(volume_);
  set3(u, "fv_cropMin", lo[0], lo[1], lo[2]);
  set3(u, "fv_cropMax", hi[0], hi[1], hi[2]);
}

void IsoSurfaceShader::setTransfer(const std::vector<TransferPoint>& points, double lo, double hi,
                                   double unitMm, double overlay) {
  const TransferTable table = buildTransferTable(points, lo, hi);
  float values[256][4];
  for (int i = 0; i < 256; ++i)
    for (int c = 0; c < 4; ++c) values[i][c] = table[i][c];
  vtkUniforms* u = uniforms(volume_);
  u->SetUniform4fv("fv_ctTable", 256, values);
  u->SetUniformf("fv_ctUnit", float(std::max(unitMm, 1e-3)));
  u->SetUniformf("fv_ctOverlay", float(std::clamp(overlay, 0.0, 1.0)));
}

void IsoSurfaceShader::setTool(const ToolShadow& t) {
  vtkUniforms* u = uniforms(volume_);
  u->SetUniformi("fv_tool", t.enabled ? 1 : 0);
  double a[3] = {t.axis[0], t.axis[1], t.axis[2]};
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (double& c : a) c = n > 0 ? c / n : 0.0;
  set3(u, "fv_toolTip", t.tip[0], t.tip[1], t.tip[2]);
  set3(u, "fv_toolTop", t.tip[0] + a[0] * t.shaftLength, t.tip[1] + a[1] * t.shaftLength,
       t.tip[2] + a[2] * t.shaftLength);
  const float radii[2] = {float(std::max(t.burrRadius, 0.0)), float(std::max(t.shaftRadius, 0.0))};
  u->SetUniform2f("fv_toolRadii", radii);
}

}  // namespace fivrs
