#include "RenderCommand.h"

#include <cmath>
#include <iostream>
#include <optional>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "CliFail.h"
#include "app/report/RemovedVolumePictures.h"
#include "io/DataSource.h"
#include "io/replay/ReplayCarving.h"
#include "io/recording/SessionReader.h"
#include "render/CtPresets.h"
#include "vtk_ext/OffscreenRenderer.h"

const char* const kRenderUsage =
    "  render PATH --out FILE.png [--size WxH] [--preset NAME] [--smoothing N] [--shadows on|off]\n"
    "         [--shadow-method map|raymarch]\n"
    "         [--mode labels|labels-ct|dvr] [--smoothing-method fast|fivrs] [--lighting phong|matcap|lightmap]\n"
    "         [--background gradient|black|grey|white] [--sample-distance MM]\n"
    "         [--crop I0,I1,J0,J1,K0,K1] [--azimuth DEG] [--elevation DEG] [--series UID]\n"
    "         [--carve REC]              (REC: a recording folder or file; its removals are applied first)\n"
    "  render REC --removed --out FILE.png [--anatomy PATH] [--size WxH] [--azimuth DEG] [--elevation DEG]\n"
    "                                      the voxels the recording removed, coloured by segment (critical\n"
    "                                      ones red), over the faint intact anatomy\n"
    "                                      render PATH offscreen like the 3D view (needs an X display)\n";

namespace {

using fivrs::cli::fail;

bool parseNumber(const std::string& s, double* out) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) return false;
    *out = v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

struct Options {
  std::string path, out, seriesUid, carve, anatomy;
  bool removed = false;  // PATH is a recording: draw its removed volume
  int width = 512, height = 512;
  fivrs::RenderSettings settings;
  bool modeGiven = false, presetGiven = false, shadowsGiven = false;
  double azimuth = 0.0, elevation = 0.0;
};

// Fills *o from the words; returns an error message, empty on success.
std::string parse(const std::vector<std::string>& args, Options* o) {
  fivrs::RenderSettings& s = o->settings;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      return args[++i];
    };
    if (a == "--removed") {
      o->removed = true;
    } else if (a.size() > 2 && a.rfind("--", 0) == 0) {
      const std::optional<std::string> v = value();
      if (!v) return a + " needs a value; see fivrs-cli --help";
      double number = 0.0;
      if (a == "--out") {
        o->out = *v;
      } else if (a == "--size") {
        const auto x = v->find('x');
        double w = 0, h = 0;
        if (x == std::string::npos || !parseNumber(v->substr(0, x), &w) || !parseNumber(v->substr(x + 1), &h) ||
            w < 16 || h < 16 || w > 8192 || h > 8192 || w != std::floor(w) || h != std::floor(h))
          return "--size must be WxH with 16..8192 pixels each, e.g. 512x512 (got '" + *v + "')";
        o->width = int(w), o->height = int(h);
      } else if (a == "--preset") {
        if (!fivrs::findCtPreset(*v)) return "unknown preset '" + *v + "'; use one of " + fivrs::ctPresetNames();
        s.preset = *v;
        o->presetGiven = true;
      } else if (a == "--smoothing") {
        if (!parseNumber(*v, &number) || number != std::floor(number) || number < 0 || number > fivrs::kMaxSmoothingN)
          return "--smoothing takes N = 0 (off) to " + std::to_string(fivrs::kMaxSmoothingN) + " (got '" + *v + "')";
        s.smoothingN = int(number);
      } else if (a == "--shadows") {
        if (*v != "on" && *v != "off") return "--shadows takes on or off (got '" + *v + "')";
        s.shadows = *v == "on";
        o->shadowsGiven = true;
      } else if (a == "--shadow-method") {
        if (!fivrs::parseShadowMethod(*v, &s.shadowMethod)) return "--shadow-method takes map or raymarch (got '" + *v + "')";
      } else if (a == "--mode") {
        if (!fivrs::parseRenderMode(*v, &s.mode)) return "--mode takes labels, labels-ct or dvr (got '" + *v + "')";
        o->modeGiven = true;
      } else if (a == "--smoothing-method") {
        if (!fivrs::parseSmoothingMethod(*v, &s.smoothingMethod)) return "--smoothing-method takes fast or fivrs (got '" + *v + "')";
      } else if (a == "--lighting") {
        if (!fivrs::parseLighting(*v, &s.lighting)) return "--lighting takes phong, matcap or lightmap (got '" + *v + "')";
      } else if (a == "--background") {
        if (!fivrs::parseBackground(*v, &s.background)) return "--background takes gradient, black, grey or white (got '" + *v + "')";
      } else if (a == "--sample-distance") {
        if (!parseNumber(*v, &number) || number <= 0 || number > 100) return "--sample-distance takes a step in mm > 0 (got '" + *v + "')";
        s.sampleDistance = number;
      } else if (a == "--crop") {
        std::array<double, 6> c{};
        std::size_t start = 0;
        int n = 0;
        for (; n < 6 && start <= v->size(); ++n) {
          const std::size_t comma = v->find(',', start);
          const std::string part = v->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
          if (!parseNumber(part, &c[n]) || c[n] < 0 || c[n] > 1) break;
          start = comma == std::string::npos ? v->size() + 1 : comma + 1;
        }
        if (n != 6 || start != v->size() + 1 || c[0] >= c[1] || c[2] >= c[3] || c[4] >= c[5])
          return "--crop takes six fractions I0,I1,J0,J1,K0,K1 in 0..1 with each min < max (got '" + *v + "')";
        s.cropEnabled = true;
        s.crop = c;
      } else if (a == "--azimuth" || a == "--elevation") {
        if (!parseNumber(*v, &number)) return a + " takes an angle in degrees (got '" + *v + "')";
        (a == "--azimuth" ? o->azimuth : o->elevation) = number;
      } else if (a == "--series") {
        o->seriesUid = *v;
      } else if (a == "--carve") {
        o->carve = *v;
      } else if (a == "--anatomy") {
        o->anatomy = *v;
      } else {
        return "unknown option '" + a + "' for render; see fivrs-cli --help";
      }
    } else if (o->path.empty()) {
      o->path = a;
    } else {
      return "render takes one PATH (got '" + o->path + "' and '" + a + "'); see fivrs-cli --help";
    }
  }
  if (o->path.empty()) return "render needs a PATH; see fivrs-cli --help";
  if (o->out.empty()) return "render needs --out FILE.png";
  if (o->removed && !o->carve.empty()) return "--removed draws PATH's own removals; it takes no --carve";
  if (!o->removed && !o->anatomy.empty()) return "--anatomy goes with --removed (the anatomy of the recording PATH)";
  return {};
}

int renderDataset(std::shared_ptr<const fivrs::Dataset> dataset, const Options& o) {
  std::string why;
  if (!fivrs::OffscreenRenderer::displayAvailable(&why)) return fail("render needs OpenGL on X: " + why);
  fivrs::OffscreenRenderer renderer(o.width, o.height);
  renderer.setSettings(o.settings);
  renderer.setDataset(dataset);
  if (renderer.scene().mode() == fivrs::VolumeScene::Mode::Empty)
    return fail("'" + o.path + "' has nothing to draw (no segments and no intensity image)");
  vtkCamera* camera = renderer.renderer()->GetActiveCamera();
  camera->Azimuth(o.azimuth);
  camera->Elevation(o.elevation);
  camera->OrthogonalizeViewUp();
  if (!renderer.writePng(o.out, &why)) return fail(why);
  return 0;
}

}  // namespace

int runRender(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << "usage: fivrs-cli\n" << kRenderUsage;
    return 0;
  }
  Options o;
  if (const std::string error = parse(args, &o); !error.empty()) return fail(error);
  if (o.removed) {
    const fivrs::report::RemovedView view =
        fivrs::report::removedVolumeOf(fivrs::recording::readRecording(o.path), o.anatomy);
    std::vector<fivrs::RgbImage> images;
    std::string why;
    if (!fivrs::report::renderViews(view, o.width, o.height, {{o.azimuth, o.elevation}}, &images, &why, o.settings,
                                    o.shadowsGiven && o.settings.shadows))
      return fail("render needs OpenGL on X: " + why);
    if (!fivrs::report::toImage(images[0]).save(QString::fromStdString(o.out)))
      return fail("cannot write " + o.out);
    return 0;
  }
  fivrs::LoadOptions load;
  load.seriesUid = o.seriesUid;
  const fivrs::LoadResult result = fivrs::loadDataSource(o.path, load);
  if (!result.ok())
    return fail(result.error.empty() ? "no volume could be loaded from '" + o.path + "'" : result.error);
  if (result.datasets.size() > 1) {
    std::string ids;
    for (const auto& d : result.datasets) ids += (ids.empty() ? "" : ", ") + d->id;
    return fail("'" + o.path + "' holds " + std::to_string(result.datasets.size()) +
                " volumes; pick one with --series (" + ids + ")");
  }
  std::shared_ptr<fivrs::Dataset> dataset = result.datasets.front();
  if (!o.carve.empty()) {
    // The recording's removals, applied to this anatomy (its grid must be the recording's).
    const fivrs::recording::Recording rec = fivrs::recording::readRecording(o.carve);
    if (!rec.meta.anatomySha256.empty() && fivrs::recording::anatomySha256(*dataset) != rec.meta.anatomySha256)
      std::cerr << "warning: '" << o.path << "' is not the anatomy '" << rec.meta.anatomy
                << "' the recording was made on (SHA-256 differs); carving it anyway\n";
    dataset = fivrs::drilledAnatomy(*dataset, fivrs::recording::removedMaskAt(rec, dataset->geometry()));
  }
  // A preset names a CT look: asking for one without a mode means "show the CT".
  if (o.presetGiven && !o.modeGiven) o.settings.mode = fivrs::RenderMode::Dvr;
  return renderDataset(dataset, o);
}
