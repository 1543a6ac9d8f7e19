#include "PupilCalibration.h"

#include <msgpack.hpp>

#include <algorithm>

namespace fivrs::eyetracking::pupil {

namespace {

using Packer = msgpack::packer<msgpack::sbuffer>;

void packString(Packer& p, const std::string& s) {
  p.pack_str(uint32_t(s.size()));
  p.pack_str_body(s.data(), uint32_t(s.size()));
}

// A dictionary whose first entry is the subject, then `entries` more written by `body`.
template <typename Body>
PupilNotification notification(const std::string& subject, uint32_t entries, Body body) {
  msgpack::sbuffer buffer;
  Packer p(buffer);
  p.pack_map(entries + 1);
  packString(p, "subject");
  packString(p, subject);
  body(p);
  return {subject, std::string(buffer.data(), buffer.size())};
}

std::string text(const msgpack::object& o) {
  if (o.type == msgpack::type::STR) return {o.via.str.ptr, o.via.str.size};
  if (o.type == msgpack::type::BIN) return {o.via.bin.ptr, o.via.bin.size};
  return {};
}

}  // namespace

double hmdOutlierThreshold(const CalibrationSetup& setup) {
  return 35.0 * std::max(setup.frameWidth, setup.frameHeight) / 1000.0;
}

PupilNotification startPluginNotification(const std::string& plugin) {
  return notification("start_plugin", 2, [&](Packer& p) {
    packString(p, "name");
    packString(p, plugin);
    packString(p, "args");
    p.pack_map(0);
  });
}

PupilNotification shouldStartNotification(const CalibrationSetup& setup) {
  return notification("calibration.should_start", 2, [&](Packer& p) {
    packString(p, "hmd_video_frame_size");
    p.pack_array(2);
    p.pack_int(setup.frameWidth);
    p.pack_int(setup.frameHeight);
    packString(p, "outlier_threshold");
    p.pack_double(hmdOutlierThreshold(setup));
  });
}

PupilNotification referenceNotification(const std::vector<CalibrationReference>& references, double pupilOffset) {
  return notification("calibration.add_ref_data", 1, [&](Packer& p) {
    packString(p, "ref_data");
    p.pack_array(uint32_t(2 * references.size()));
    for (const CalibrationReference& r : references)
      for (int eye = 0; eye < 2; ++eye) {  // Pupil matches each eye's pupil data to its own list
        p.pack_map(4);
        packString(p, "norm_pos");
        p.pack_array(2);
        p.pack_double(r.normX);
        p.pack_double(r.normY);
        packString(p, "mm_pos");
        p.pack_array(3);
        for (double v : r.mm) p.pack_double(v);
        packString(p, "timestamp");
        p.pack_double(r.time + pupilOffset);
        packString(p, "id");
        p.pack_int(eye);
      }
  });
}

PupilNotification shouldStopNotification() {
  return notification("calibration.should_stop", 0, [](Packer&) {});
}

std::optional<CalibrationNotice> readCalibrationNotice(const void* payload, std::size_t size) {
  try {
    const msgpack::object_handle handle = msgpack::unpack(static_cast<const char*>(payload), size);
    const msgpack::object& m = handle.get();
    if (m.type != msgpack::type::MAP) return std::nullopt;
    std::string subject, reason;
    for (uint32_t n = 0; n < m.via.map.size; ++n) {
      const std::string key = text(m.via.map.ptr[n].key);
      if (key == "subject") subject = text(m.via.map.ptr[n].val);
      else if (key == "reason") reason = text(m.via.map.ptr[n].val);
    }
    if (subject == "calibration.successful") return CalibrationNotice{true, {}};
    if (subject == "calibration.failed") return CalibrationNotice{false, reason.empty() ? "no reason given" : reason};
  } catch (const msgpack::unpack_error&) {
  } catch (const msgpack::type_error&) {
  }
  return std::nullopt;
}

}  // namespace fivrs::eyetracking::pupil
