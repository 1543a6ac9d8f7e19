// Pupil Capture's messages into samples (plugins/pupil/PupilDecoder): the fields read, numbers
// of any msgpack type, keys as str or bin, what is invalid, and one sample per eye frame in one
// unit per eye (2D and 3D data of a frame; an eye without a 3D model stays in pixels).
#include <QtTest>
#include <cmath>
#include <msgpack.hpp>

#include "plugins/pupil/PupilDecoder.h"

using fivrs::eyetracking::pupil::PupilDecoder;
using Result = PupilDecoder::Result;
namespace sim = fivrs::sim;

namespace {

// A msgpack map from (key, value) pairs; values double, int, or a vector of doubles.
struct Field {
  std::string key;
  enum { Number, Integer, Array, Text } kind = Number;
  double number = 0;
  std::vector<double> array;
  std::string text;
};
Field num(std::string k, double v) { return {std::move(k), Field::Number, v, {}, {}}; }
Field integer(std::string k, double v) { return {std::move(k), Field::Integer, v, {}, {}}; }
Field arr(std::string k, std::vector<double> v) { return {std::move(k), Field::Array, 0, std::move(v), {}}; }
Field text(std::string k, std::string v) { return {std::move(k), Field::Text, 0, {}, std::move(v)}; }

std::string pack(const std::vector<Field>& fields, bool binKeys = false) {
  msgpack::sbuffer buffer;
  msgpack::packer<msgpack::sbuffer> p(buffer);
  p.pack_map(uint32_t(fields.size()));
  for (const Field& f : fields) {
    if (binKeys) {
      p.pack_bin(uint32_t(f.key.size()));
      p.pack_bin_body(f.key.data(), uint32_t(f.key.size()));
    } else {
      p.pack(f.key);
    }
    switch (f.kind) {
      case Field::Number: p.pack(f.number); break;
      case Field::Integer: p.pack(int64_t(f.number)); break;
      case Field::Array: p.pack(f.array); break;
      case Field::Text: p.pack(f.text); break;
    }
  }
  return std::string(buffer.data(), buffer.size());
}

Result decode(PupilDecoder& d, const std::string& topic, const std::string& payload, sim::GazeBatch& out,
              double offset = 0.0) {
  return d.decode(topic, payload.data(), payload.size(), offset, out);
}

}  // namespace

class TestPupilDecoder : public QObject {
  Q_OBJECT
 private slots:
  void gaze() {
    PupilDecoder d;
    sim::GazeBatch out;
    QCOMPARE(decode(d, "gaze.3d.01.",
                    pack({text("topic", "gaze.3d.01."), arr("norm_pos", {0.25, 0.75}), num("confidence", 0.9),
                          num("timestamp", 100.5), arr("gaze_point_3d", {1, 2, 300}),
                          arr("base_data", {1, 2, 3})}),
                    out, 100.0),
             Result::Gaze);
    QCOMPARE(out.gaze.size(), std::size_t(1));
    const sim::GazeSample& g = out.gaze[0];
    QCOMPARE(g.time, 0.5);  // tracker time - offset
    QCOMPARE(g.normX, 0.25);
    QCOMPARE(g.normY, 0.75);
    QCOMPARE(g.confidence, 0.9);
    QVERIFY(g.has3d);
    QCOMPARE(g.point3d[2], 300.0);
    // No 3D point; an integer time stamp; keys packed as bytes.
    QCOMPARE(decode(d, "gaze.2d.0.", pack({arr("norm_pos", {0.5, 0.5}), integer("confidence", 1), integer("timestamp", 7)}, true), out),
             Result::Gaze);
    QCOMPARE(out.gaze.size(), std::size_t(2));
    QVERIFY(!out.gaze[1].has3d && std::isnan(out.gaze[1].point3d[0]));
    QCOMPARE(out.gaze[1].time, 7.0);
  }

  void invalidMessages() {
    PupilDecoder d;
    sim::GazeBatch out;
    QCOMPARE(decode(d, "gaze.3d.01.", pack({num("confidence", 0.9), num("timestamp", 1)}), out), Result::Invalid);
    QCOMPARE(decode(d, "gaze.3d.01.", pack({arr("norm_pos", {0.5}), num("confidence", 0.9), num("timestamp", 1)}), out),
             Result::Invalid);
    QCOMPARE(decode(d, "gaze.3d.01.", pack({text("norm_pos", "x"), num("confidence", 0.9), num("timestamp", 1)}), out),
             Result::Invalid);
    QCOMPARE(decode(d, "gaze.3d.01.", std::string("\xc1\xc1garbage", 9), out), Result::Invalid);
    QCOMPARE(decode(d, "gaze.3d.01.", std::string("\x93\x01", 2), out), Result::Invalid);  // array, cut short
    msgpack::sbuffer array;
    msgpack::pack(array, std::vector<int>{1, 2});
    QCOMPARE(decode(d, "gaze.3d.01.", std::string(array.data(), array.size()), out), Result::Invalid);
    QCOMPARE(decode(d, "pupil.7.2d", pack({integer("id", 7), num("diameter", 3), num("confidence", 1), num("timestamp", 1)}), out),
             Result::Invalid);  // no such eye
    QCOMPARE(decode(d, "notify.recording.started", pack({num("timestamp", 1)}), out), Result::Skipped);
    QVERIFY(out.empty());
  }

  void oneSamplePerFrameOneUnitPerEye() {
    PupilDecoder d;
    sim::GazeBatch out;
    const auto pupil2d = [](int eye, double t, double px) {
      return pack({integer("id", eye), num("timestamp", t), num("confidence", 0.9), num("diameter", px)});
    };
    const auto pupil3d = [](int eye, double t, double px, double mm) {
      return pack({integer("id", eye), num("timestamp", t), num("confidence", 0.9), num("diameter", px),
                   num("diameter_3d", mm)});
    };
    // Eye 0 with the 3D detector: 2D then 3D of each frame -> one sample, mm.
    QCOMPARE(decode(d, "pupil.0.2d", pupil2d(0, 1.0, 40), out), Result::Held);
    QCOMPARE(decode(d, "pupil.0.3d", pupil3d(0, 1.0, 40, 3.5), out), Result::Pupil);
    QCOMPARE(decode(d, "pupil.0.2d", pupil2d(0, 1.01, 41), out), Result::Skipped);
    QCOMPARE(decode(d, "pupil.0.3d", pupil3d(0, 1.01, 41, 3.6), out), Result::Pupil);
    QCOMPARE(out.pupil.size(), std::size_t(2));
    QVERIFY(out.pupil[0].millimetres && out.pupil[1].millimetres);
    QCOMPARE(out.pupil[1].diameter, 3.6);
    // Eye 1 without (diameter_3d 0 while its model is not fitted): px; each held until the next.
    QCOMPARE(decode(d, "pupil.1.3d", pupil3d(1, 1.0, 45, 0.0), out), Result::Held);
    QCOMPARE(decode(d, "pupil.1.2d", pupil2d(1, 1.01, 46), out), Result::Pupil);  // the one at 1.0
    QCOMPARE(out.pupil.size(), std::size_t(3));
    QCOMPARE(out.pupil[2].eye, 1);
    QCOMPARE(out.pupil[2].time, 1.0);
    QVERIFY(!out.pupil[2].millimetres);
    QCOMPARE(out.pupil[2].diameter, 45.0);
    d.flush(out);  // the one at 1.01
    QCOMPARE(out.pupil.size(), std::size_t(4));
    QCOMPARE(out.pupil[3].diameter, 46.0);
    // The eye from the topic when the datum has no id.
    QCOMPARE(decode(d, "pupil.1.2d", pack({num("timestamp", 2), num("confidence", 0.9), num("diameter", 47)}), out),
             Result::Held);
    d.flush(out);
    QCOMPARE(out.pupil.back().eye, 1);
    // reset() forgets that eye 0 was in mm.
    d.reset();
    QCOMPARE(decode(d, "pupil.0.2d", pupil2d(0, 3.0, 40), out), Result::Held);
  }
};

QTEST_GUILESS_MAIN(TestPupilDecoder)
#include "test_pupil_decoder.moc"
