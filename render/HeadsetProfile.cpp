#include "HeadsetProfile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "LensDistortion.h"

namespace fivrs {

namespace {

using nlohmann::json;

const char* const kFixHint = "; fix it or start from resources/headsets/vive-pro.json";

// The FIVRS Vive Pro setup (AMBF HMD plugin): its coefficients and lens separation, with the
// panel size that plugin used (OpenHMD's Vive figures, 122.822 x 68.234 mm for both eyes; the Vive
// Pro's own 3.5" 1440x1600 panels are about 59.5 x 66.1 mm, which moves the lens centre by
// 0.1 mm) and its lens height (33.896 mm). Chromatic correction: FIVRS ran with none (1, 1, 1);
// the preset uses OpenHMD/Oculus' usual 0.996 / 1.014 so the correction is on by default.
HeadsetProfile vivePro() {
  HeadsetProfile p;
  p.name = "vive-pro";
  p.description = "HTC Vive Pro with FIVRS's lens warp (AMBF HMD plugin)";
  p.eyeWidth = 1440;
  p.eyeHeight = 1600;
  p.ipdMm = 63.0;
  p.convergenceMm = 0.0;
  p.verticalFovDeg = 110.0;  // the headset's nominal field
  p.screenWidthMm = 61.411;
  p.screenHeightMm = 68.234;
  p.lensSeparationMm = 57.863;
  p.lensVerticalMm = 33.896;
  p.model = DistortionModel::Fivrs;
  p.k1 = 0.098, p.k2 = 0.324, p.k3 = -0.241, p.scale = 0.89;
  return p;
}

HeadsetProfile generic() {
  HeadsetProfile p;  // the struct's defaults: a Vive/Rift-sized panel, lens centred on each eye
  p.description = "Generic 1080x1200 per eye headset, centred lenses (Oculus-style k1 0.22, k2 0.24)";
  return p;
}

const std::set<std::string> kTopFields{"name", "description", "eye_width", "eye_height", "render_scale",
                                       "ipd_mm", "convergence_mm", "vertical_fov_deg", "screen_width_mm",
                                       "screen_height_mm", "lens_separation_mm", "lens_vertical_mm",
                                       "distortion", "chromatic_aberration"};
const std::set<std::string> kDistortionFields{"model", "k1", "k2", "k3", "scale"};
const std::set<std::string> kChromaFields{"r", "g", "b"};

std::string joined(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Reads fields with one error style: "<source>: field 'x' <what is wrong>; <what to do>".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  bool fail(const std::string& field, const std::string& what) {
    if (error_.empty()) error_ = source_ + ": field '" + field + "' " + what + kFixHint;
    return false;
  }
  const std::string& error() const { return error_; }
  const std::string& source() const { return source_; }

  bool checkKnown(const json& obj, const std::set<std::string>& known, const std::string& prefix) {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!known.count(it.key()))
        return fail(prefix + it.key(), "is not a headset profile field (known: " + joined(known) + ")");
    return true;
  }

  bool number(const json& obj, const char* key, const std::string& field, double* out) {
    const auto it = obj.find(key);
    if (it == obj.end()) return true;
    if (!it->is_number()) return fail(field, "must be a number, not " + it->dump());
    const double v = it->get<double>();
    if (!std::isfinite(v)) return fail(field, "must be finite");
    *out = v;
    return true;
  }

  bool integer(const json& obj, const char* key, int* out) {
    const auto it = obj.find(key);
    if (it == obj.end()) return true;
    if (!it->is_number_integer() || it->get<long long>() < 1 || it->get<long long>() > 16384)
      return fail(key, "must be a whole number of pixels in 1..16384, not " + it->dump());
    *out = it->get<int>();
    return true;
  }

  bool text(const json& obj, const char* key, std::string* out) {
    const auto it = obj.find(key);
    if (it == obj.end()) return true;
    if (!it->is_string()) return fail(key, "must be a string, not " + it->dump());
    *out = it->get<std::string>();
    return true;
  }

 private:
  std::string source_, error_;
};

}  // namespace

const char* toString(DistortionModel m) { return m == DistortionModel::Fivrs ? "fivrs" : "polynomial"; }

bool HeadsetProfile::operator==(const HeadsetProfile& o) const {
  return name == o.name && description == o.description && eyeWidth == o.eyeWidth &&
         eyeHeight == o.eyeHeight && renderScale == o.renderScale && ipdMm == o.ipdMm &&
         convergenceMm == o.convergenceMm && verticalFovDeg == o.verticalFovDeg &&
         screenWidthMm == o.screenWidthMm && screenHeightMm == o.screenHeightMm &&
         lensSeparationMm == o.lensSeparationMm && lensVerticalMm == o.lensVerticalMm && model == o.model &&
         k1 == o.k1 && k2 == o.k2 && k3 == o.k3 && scale == o.scale && chroma[0] == o.chroma[0] &&
         chroma[1] == o.chroma[1] && chroma[2] == o.chroma[2];
}

std::vector<std::string> HeadsetProfile::presetNames() { return {"vive-pro", "generic"}; }

bool HeadsetProfile::preset(const std::string& name, HeadsetProfile* out) {
  if (name == "vive-pro") *out = vivePro();
  else if (name == "generic") *out = generic();
  else return false;
  return true;
}

std::string HeadsetProfile::validate() const {
  auto range = [](const char* field, double v, double lo, double hi, const char* unit) {
    std::ostringstream s;
    s << "field '" << field << "' is " << v << unit << ", outside " << lo << ".." << hi << unit;
    return s.str();
  };
  if (eyeWidth < 1 || eyeWidth > 16384) return range("eye_width", eyeWidth, 1, 16384, " px");
  if (eyeHeight < 1 || eyeHeight > 16384) return range("eye_height", eyeHeight, 1, 16384, " px");
  if (!(renderScale > 0.05 && renderScale <= 1.0)) return range("render_scale", renderScale, 0.05, 1, "");
  if (!(ipdMm >= 0 && ipdMm <= 100)) return range("ipd_mm", ipdMm, 0, 100, " mm");
  if (!(convergenceMm >= 0 && convergenceMm <= 1e6)) return range("convergence_mm", convergenceMm, 0, 1e6, " mm");
  if (!(verticalFovDeg == 0 || (verticalFovDeg >= 1 && verticalFovDeg <= 170)))
    return range("vertical_fov_deg", verticalFovDeg, 1, 170, " deg") + " (or 0 for the camera's view angle)";
  if (!(screenWidthMm > 1 && screenWidthMm <= 1000)) return range("screen_width_mm", screenWidthMm, 1, 1000, " mm");
  if (!(screenHeightMm > 1 && screenHeightMm <= 1000)) return range("screen_height_mm", screenHeightMm, 1, 1000, " mm");
  if (!(lensSeparationMm >= 0 && lensSeparationMm <= 2 * screenWidthMm))
    return range("lens_separation_mm", lensSeparationMm, 0, 2 * screenWidthMm, " mm") + " (twice the screen width)";
  if (lensVerticalMm > screenHeightMm)
    return range("lens_vertical_mm", lensVerticalMm, 0, screenHeightMm, " mm") + " (the screen height)";
  if (!(scale > 0.1 && scale <= 10)) return range("distortion.scale", scale, 0.1, 10, "");
  const char* channel[3] = {"chromatic_aberration.r", "chromatic_aberration.g", "chromatic_aberration.b"};
  for (int c = 0; c < 3; ++c)
    if (!(chroma[c] >= 0.8 && chroma[c] <= 1.2)) return range(channel[c], chroma[c], 0.8, 1.2, "");
  // A mapping that turns back on itself inside the panel shows parts of the image twice.
  const LensDistortion lens(*this);
  const double rhoMax = lens.cornerRadius();
  double previous = 0.0;
  for (int i = 1; i <= 400; ++i) {
    const double rho = rhoMax * i / 400.0;
    const double f = rho * lens.radialFactor(rho);
    if (f <= previous) {
      std::ostringstream s;
      s << "fields 'distortion.k1..k3' make the lens mapping fold over at r = " << rho
        << " (the source radius must grow with the panel radius up to the corners, r = " << rhoMax << ")";
      return s.str();
    }
    previous = f;
  }
  return {};
}

bool HeadsetProfile::fromJson(const std::string& text, HeadsetProfile* out, std::string* error,
                              const std::string& source) {
  auto setError = [&](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    return setError(source + ": not valid JSON (" + e.what() + ")" + kFixHint);
  }
  if (!doc.is_object()) return setError(source + ": must be a JSON object of profile fields" + kFixHint);
  HeadsetProfile p;
  Reader r(source);
  bool ok = r.checkKnown(doc, kTopFields, "") && r.text(doc, "name", &p.name) &&
            r.text(doc, "description", &p.description) && r.integer(doc, "eye_width", &p.eyeWidth) &&
            r.integer(doc, "eye_height", &p.eyeHeight) &&
            r.number(doc, "render_scale", "render_scale", &p.renderScale) &&
            r.number(doc, "ipd_mm", "ipd_mm", &p.ipdMm) &&
            r.number(doc, "convergence_mm", "convergence_mm", &p.convergenceMm) &&
            r.number(doc, "vertical_fov_deg", "vertical_fov_deg", &p.verticalFovDeg) &&
            r.number(doc, "screen_width_mm", "screen_width_mm", &p.screenWidthMm) &&
            r.number(doc, "screen_height_mm", "screen_height_mm", &p.screenHeightMm) &&
            r.number(doc, "lens_separation_mm", "lens_separation_mm", &p.lensSeparationMm) &&
            r.number(doc, "lens_vertical_mm", "lens_vertical_mm", &p.lensVerticalMm);
  if (ok && doc.contains("distortion")) {
    const json& d = doc["distortion"];
    if (!d.is_object()) {
      ok = r.fail("distortion", "must be an object {\"model\", \"k1\", \"k2\", \"k3\", \"scale\"}");
    } else {
      std::string model = toString(p.model);
      ok = r.checkKnown(d, kDistortionFields, "distortion.") && r.text(d, "model", &model) &&
           r.number(d, "k1", "distortion.k1", &p.k1) && r.number(d, "k2", "distortion.k2", &p.k2) &&
           r.number(d, "k3", "distortion.k3", &p.k3) && r.number(d, "scale", "distortion.scale", &p.scale);
      if (ok && model == "fivrs") p.model = DistortionModel::Fivrs;
      else if (ok && model == "polynomial") p.model = DistortionModel::Polynomial;
      else if (ok) ok = r.fail("distortion.model", "is \"" + model + "\"; use \"fivrs\" or \"polynomial\"");
    }
  }
  if (ok && doc.contains("chromatic_aberration")) {
    const json& c = doc["chromatic_aberration"];
    if (!c.is_object())
      ok = r.fail("chromatic_aberration", "must be an object {\"r\": 0.996, \"g\": 1.0, \"b\": 1.014}");
    else
      ok = r.checkKnown(c, kChromaFields, "chromatic_aberration.") &&
           r.number(c, "r", "chromatic_aberration.r", &p.chroma[0]) &&
           r.number(c, "g", "chromatic_aberration.g", &p.chroma[1]) &&
           r.number(c, "b", "chromatic_aberration.b", &p.chroma[2]);
  }
  if (ok && doc.contains("lens_vertical_mm") && p.lensVerticalMm < 0)
    ok = r.fail("lens_vertical_mm", "must be >= 0 mm (leave it out for half the screen height)");
  if (!ok) return setError(r.error());
  if (const std::string invalid = p.validate(); !invalid.empty()) return setError(source + ": " + invalid + kFixHint);
  *out = p;
  return true;
}

bool HeadsetProfile::fromJsonFile(const std::string& path, HeadsetProfile* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error)
      *error = "cannot read headset profile '" + path + "'; check the path, or name a preset (" +
               presetNames()[0] + ", " + presetNames()[1] + ")";
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  return fromJson(text.str(), out, error, "headset profile '" + path + "'");
}

bool HeadsetProfile::load(const std::string& pathOrPreset, HeadsetProfile* out, std::string* error) {
  if (preset(pathOrPreset, out)) return true;
  return fromJsonFile(pathOrPreset, out, error);
}

std::string HeadsetProfile::toJson() const {
  // Insertion order as documented (nlohmann's ordered_json), so files read like the examples.
  nlohmann::ordered_json j;
  j["name"] = name;
  if (!description.empty()) j["description"] = description;
  j["eye_width"] = eyeWidth;
  j["eye_height"] = eyeHeight;
  j["render_scale"] = renderScale;
  j["ipd_mm"] = ipdMm;
  j["convergence_mm"] = convergenceMm;
  j["vertical_fov_deg"] = verticalFovDeg;
  j["screen_width_mm"] = screenWidthMm;
  j["screen_height_mm"] = screenHeightMm;
  j["lens_separation_mm"] = lensSeparationMm;
  if (lensVerticalMm >= 0) j["lens_vertical_mm"] = lensVerticalMm;  // absent: half the height
  j["distortion"] = {{"model", toString(model)}, {"k1", k1}, {"k2", k2}, {"k3", k3}, {"scale", scale}};
  j["chromatic_aberration"] = {{"r", chroma[0]}, {"g", chroma[1]}, {"b", chroma[2]}};
  return j.dump(2) + "\n";
}

}  // namespace fivrs
