#include "PupilDecoder.h"

#include <msgpack.hpp>

#include <cmath>
#include <optional>

namespace fivrs::eyetracking::pupil {

namespace {

using Result = PupilDecoder::Result;

std::string_view keyText(const msgpack::object& k) {
  if (k.type == msgpack::type::STR) return {k.via.str.ptr, k.via.str.size};
  if (k.type == msgpack::type::BIN) return {k.via.bin.ptr, k.via.bin.size};  // packed from bytes
  return {};
}

const msgpack::object* field(const msgpack::object& map, std::string_view name) {
  for (uint32_t n = 0; n < map.via.map.size; ++n)
    if (keyText(map.via.map.ptr[n].key) == name) return &map.via.map.ptr[n].val;
  return nullptr;
}

std::optional<double> number(const msgpack::object* o) {
  if (!o) return std::nullopt;
  switch (o->type) {
    case msgpack::type::POSITIVE_INTEGER: return double(o->via.u64);
    case msgpack::type::NEGATIVE_INTEGER: return double(o->via.i64);
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64: return std::isfinite(o->via.f64) ? std::optional<double>(o->via.f64) : std::nullopt;
    default: return std::nullopt;
  }
}

// An array of `n` numbers into `out`.
bool numbers(const msgpack::object* o, std::size_t n, double* out) {
  if (!o || o->type != msgpack::type::ARRAY || o->via.array.size < n) return false;
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<double> v = number(&o->via.array.ptr[k]);
    if (!v) return false;
    out[k] = *v;
  }
  return true;
}

Result decodeGaze(const msgpack::object& m, double offset, sim::GazeBatch& out) {
  const std::optional<double> t = number(field(m, "timestamp")), c = number(field(m, "confidence"));
  double norm[2];
  if (!t || !c || !numbers(field(m, "norm_pos"), 2, norm)) return Result::Invalid;
  sim::GazeSample s;
  s.time = *t - offset;
  s.normX = norm[0];
  s.normY = norm[1];
  s.confidence = *c;
  s.has3d = numbers(field(m, "gaze_point_3d"), 3, s.point3d);
  if (!s.has3d) s.point3d[0] = s.point3d[1] = s.point3d[2] = NAN;
  out.gaze.push_back(s);
  return Result::Gaze;
}

// The eye: the datum's id, else the digit in "pupil.<eye>...".
int eyeOf(const msgpack::object& m, std::string_view topic) {
  if (const std::optional<double> id = number(field(m, "id"))) return int(*id);
  if (topic.size() > 6 && topic[6] >= '0' && topic[6] <= '9') return topic[6] - '0';
  return -1;
}

Result decodePupil(const msgpack::object& m, std::string_view topic, double offset, PupilDecoder::Eye* eyes,
                   sim::GazeBatch& out) {
  const std::optional<double> t = number(field(m, "timestamp")), c = number(field(m, "confidence"));
  const std::optional<double> px = number(field(m, "diameter")), mm = number(field(m, "diameter_3d"));
  const int eye = eyeOf(m, topic);
  if (!t || !c || (!px && !mm) || eye < 0 || eye >= PupilDecoder::kEyes) return Result::Invalid;
  PupilDecoder::Eye& e = eyes[eye];
  sim::PupilSample s;
  s.time = *t - offset;
  s.eye = eye;
  s.confidence = *c;
  // diameter_3d is 0 (or absent) while the 3D eye model is not fitted yet: no millimetres then.
  if (mm && *mm > 0) {
    s.diameter = *mm;
    s.millimetres = true;
    // The held 2D datum of this frame is replaced; one of an earlier frame is still news.
    if (e.held && e.pending.time != s.time && !e.millimetres) out.pupil.push_back(e.pending);
    e.held = false;
    e.millimetres = true;
    out.pupil.push_back(s);
    return Result::Pupil;
  }
  if (e.millimetres || !px) return Result::Skipped;  // the 3D datum of this frame carries it
  s.diameter = *px;
  Result r = Result::Held;
  if (e.held && e.pending.time != s.time) {
    out.pupil.push_back(e.pending);
    r = Result::Pupil;
  }
  e.pending = s;
  e.held = true;
  return r;
}

}  // namespace

PupilDecoder::Result PupilDecoder::decode(std::string_view topic, const void* payload, std::size_t size, double offset,
                                          sim::GazeBatch& out) {
  const bool gaze = topic.rfind("gaze", 0) == 0, pupil = topic.rfind("pupil.", 0) == 0;
  if (!gaze && !pupil) return Result::Skipped;
  try {
    const msgpack::object_handle handle = msgpack::unpack(static_cast<const char*>(payload), size);
    const msgpack::object& m = handle.get();
    if (m.type != msgpack::type::MAP) return Result::Invalid;
    return gaze ? decodeGaze(m, offset, out) : decodePupil(m, topic, offset, eyes_, out);
  } catch (const std::exception&) {
    return Result::Invalid;  // not msgpack (or cut short)
  }
}

void PupilDecoder::flush(sim::GazeBatch& out) {
  for (Eye& e : eyes_) {
    if (e.held) out.pupil.push_back(e.pending);
    e.held = false;
  }
}

void PupilDecoder::reset() {
  for (Eye& e : eyes_) e = Eye{};
}

}  // namespace fivrs::eyetracking::pupil
