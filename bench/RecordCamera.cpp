// Camera frames for the recording benchmarks: rendered-looking synthetic images and the writer
// that stores them the way the recorder stores its rows.
#include "RecordBench.h"
#include "core/CameraFrame.h"
#include "io/recording/VisionWriter.h"

namespace fivrs::bench::record {
namespace {
// ---------------------------------------------------------------------------------------------
// Camera frames: what the FIVRS simulator recorded per frame (INTERFACES.md /vision_data:
// l_img, r_img, segm (H,W,3) uint8, depth (H,W) float32 mm). Rendered-looking synthetic frames:
// a shaded, textured bone surface with a drilled groove, the nerve showing through it, a sinus,
// drapes around the opening, and the burr and its shaft moving from frame to frame.


using Frame = CameraFrame;

double hash2(int x, int y) {
  uint32_t h = static_cast<uint32_t>(x) * 374761393u + static_cast<uint32_t>(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return double((h ^ (h >> 16)) & 0xffff) / 65535.0;
}
double valueNoise(double x, double y) {
  const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
  const double fx = x - xi, fy = y - yi;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = hash2(xi, yi), b = hash2(xi + 1, yi), c = hash2(xi, yi + 1), d = hash2(xi + 1, yi + 1);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

Frame renderFrame(int index) {
  Frame f;
  f.width = kW;
  f.height = kH;
  f.left.resize(std::size_t(kW) * kH * 3);
  f.right.resize(f.left.size());
  f.segmentation.resize(f.left.size());
  f.depthMm.resize(std::size_t(kW) * kH);
  const double phase = 0.4 * index;
  const double bx = 16 + 6 * std::sin(phase), by = 12 + 4 * std::cos(0.7 * phase), br = 2.0;
  auto groove = [](double x, double y) { return y - (12 + 3 * std::sin(0.3 * x)); };
  auto height = [&](double x, double y) {
    const double g = groove(x, y);
    return 1.5 * std::sin(0.35 * x) * std::cos(0.27 * y) + 0.4 * valueNoise(0.8 * x, 0.8 * y) -
           1.8 * std::exp(-g * g / 6.0) - 1.2 * std::exp(-((x - bx) * (x - bx) + (y - by) * (y - by)) / 4.0);
  };
  const double lx = -0.4, ly = -0.5, lz = 0.77;  // light direction
  for (int eye = 0; eye < 2; ++eye) {
    std::vector<uint8_t>& img = eye == 0 ? f.left : f.right;
    const double shift = eye == 0 ? 0.0 : 0.8;  // stereo disparity, mm
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u) {
        const double x = (u - 320) / 20.0 + 16 + shift, y = (v - 240) / 20.0 + 12;
        const std::size_t p = std::size_t(v) * kW + u;
        double rgb[3];
        uint8_t label[3];
        float depth;
        const double ex = (u - 320) / 300.0, ey = (v - 240) / 220.0;
        const double dx = x - bx, dy = y - by;
        const double shaftT = std::clamp((dx * 0.8 + dy * -0.6), 0.0, 20.0);
        const double shaftD = std::hypot(dx - 0.8 * shaftT, dy + 0.6 * shaftT);
        if (dx * dx + dy * dy < br * br) {  // the burr: a shiny sphere
          const double nz = std::sqrt(1 - (dx * dx + dy * dy) / (br * br)), nx = dx / br, ny = dy / br;
          const double diff = std::max(0.0, nx * lx + ny * ly + nz * lz);
          const double spec = std::pow(std::max(0.0, 2 * diff * nz - lz), 20);
          for (int c = 0; c < 3; ++c) rgb[c] = 0.7 * (0.2 + 0.8 * diff) + 0.3 * spec;
          label[0] = label[1] = label[2] = 128;
          depth = float(100.0 - 2.0 - br * nz);
        } else if (shaftT > 0 && shaftD < 0.5) {  // the shaft
          const double s = 0.5 + 0.4 * (0.5 - shaftD);
          rgb[0] = rgb[1] = s;
          rgb[2] = s * 1.05;
          label[0] = label[1] = label[2] = 160;
          depth = float(95.0 - 0.2 * shaftT);
        } else if (ex * ex + ey * ey < 1.0) {  // bone in the opening
          const double h = height(x, y);
          const double hx = (height(x + 0.05, y) - height(x - 0.05, y)) / 0.1;
          const double hy = (height(x, y + 0.05) - height(x, y - 0.05)) / 0.1;
          const double n = std::sqrt(hx * hx + hy * hy + 1);
          const double diff = std::max(0.0, (-hx * lx - hy * ly + lz) / n);
          const double tex = 0.88 + 0.12 * valueNoise(3 * x, 3 * y);
          double alb[3] = {0.93 * tex, 0.87 * tex, 0.72 * tex};
          const double g = groove(x, y);
          const bool nerve = std::fabs(g) < 0.6 && x > 8 && x < 26;
          const bool sinus = (x - 26) * (x - 26) + (y - 6) * (y - 6) < 9;
          if (nerve) alb[0] = 0.95, alb[1] = 0.85, alb[2] = 0.35;
          if (sinus) alb[0] = 0.45, alb[1] = 0.35, alb[2] = 0.6;
          const double spec = 0.15 * std::pow(diff, 12);
          for (int c = 0; c < 3; ++c) rgb[c] = alb[c] * (0.25 + 0.75 * diff) + spec;
          const uint8_t bone[3] = {230, 216, 166}, nv[3] = {255, 255, 0}, sv[3] = {0, 0, 255};
          std::memcpy(label, nerve ? nv : sinus ? sv : bone, 3);
          depth = float(100.0 - h);
        } else {  // drapes
          const double s = 0.12 + 0.05 * valueNoise(0.3 * x, 0.3 * y);
          rgb[0] = s * 0.5;
          rgb[1] = s;
          rgb[2] = s * 0.7;
          label[0] = label[1] = label[2] = 0;
          depth = 105.0f;
        }
        for (int c = 0; c < 3; ++c) img[p * 3 + c] = static_cast<uint8_t>(std::clamp(rgb[c], 0.0, 1.0) * 255.0 + 0.5);
        if (eye == 0) {
          std::memcpy(&f.segmentation[p * 3], label, 3);
          f.depthMm[p] = depth;
        }
      }
  }
  return f;
}

const std::vector<Frame>& frames() {
  static std::vector<Frame> all = [] {
    std::vector<Frame> v;
    for (int i = 0; i < 12; ++i) v.push_back(renderFrame(i));
    return v;
  }();
  return all;
}

// The recorder's own camera writer (io/recording/VisionWriter) in a file of its own, in SWMR
// mode like a batch file, flushed every 0.5 s of wall time.
class VisionFile {
 public:
  explicit VisionFile(const std::string& path, recording::CameraCompression compression, bool viaHdf5 = false,
                      int width = kW, int height = kH)
      : file_(path, H5F_ACC_EXCL, H5::FileCreatPropList::DEFAULT, recording::fileAccess(true)),
        writer_(file_, width, height, compression, viaHdf5) {
    if (H5Fstart_swmr_write(file_.getId()) < 0) throw std::runtime_error("H5Fstart_swmr_write failed");
  }
  void write(double time, Frame& f) {
    f.time = time;
    writer_.add(f);
  }
  void flush() { file_.flush(H5F_SCOPE_GLOBAL); }
  void close() {
    writer_.close();
    file_.close();
  }

 private:
  H5::H5File file_;
  recording::VisionWriter writer_;
};

}  // namespace

const std::vector<CameraFrame>& syntheticFrames() { return frames(); }

VisionResult writeVision(const std::string& path, double rateHz, double duration, Clock::time_point start,
                         recording::CameraCompression compression, const std::vector<CameraFrame>& source) {
  VisionResult res;
  std::vector<CameraFrame> all = source;  // writable (the frame's time is set), copied before the clock starts
  const double cpu0 = threadCpu();
  try {
    recording::QuietHdf5Errors quiet;
    if (all.empty()) throw std::runtime_error("no frames to write");
    VisionFile w(path, compression, false, all.front().width, all.front().height);
    const int count = static_cast<int>(std::lround(duration * rateHz));
    auto lastFlush = start;
    std::this_thread::sleep_until(start);
    for (int n = 0; n < count; ++n) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(n / rateHz));
      std::this_thread::sleep_until(due);
      const auto t0 = Clock::now();
      if (seconds(t0 - due) > 1.0 / rateHz) ++res.late;  // a whole frame period behind
      w.write(n / rateHz, all[std::size_t(n) % all.size()]);
      if (t0 - lastFlush >= std::chrono::milliseconds(500)) {
        w.flush();
        lastFlush = t0;
      }
      res.worstFrameMs = std::max(res.worstFrameMs, 1e3 * seconds(Clock::now() - t0));
      ++res.written;
    }
    w.close();
  } catch (const H5::Exception& e) {
    res.error = recording::hdf5ErrorText(e);
  } catch (const std::exception& e) {
    res.error = e.what();
  }
  res.cpu = threadCpu() - cpu0;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) res.bytes = static_cast<uint64_t>(st.st_size);
  return res;
}

// What a frame costs with another compression: the distinct frames written back to back (not
// paced) by the same writer; CPU ms and bytes per frame.

FrameCost frameCostOf(std::vector<CameraFrame> all, recording::CameraCompression compression, bool viaHdf5) {
  QTemporaryDir dir;
  const std::string path = dir.filePath("f.h5").toStdString();
  FrameCost res;
  if (all.empty()) return res;
  const double cpu0 = threadCpu();
  try {
    recording::QuietHdf5Errors quiet;
    VisionFile w(path, compression, viaHdf5, all.front().width, all.front().height);
    for (std::size_t n = 0; n < all.size(); ++n) w.write(double(n), all[n]);
    w.close();
  } catch (const std::exception&) {
    return {};
  }
  res.cpuMs = 1e3 * (threadCpu() - cpu0) / double(all.size());
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) res.mb = double(st.st_size) / 1e6 / double(all.size());
  return res;
}

FrameCost frameCost(recording::CameraCompression compression, bool viaHdf5) {
  return frameCostOf(frames(), compression, viaHdf5);
}

double gzip6FrameBytes(int count) {
  static const std::vector<double> perFrame = [] {
    std::vector<double> v;
    for (const Frame& f : frames()) {
      uLongf total = 0;
      auto add = [&](const void* data, std::size_t n) {
        std::vector<Bytef> out(compressBound(static_cast<uLong>(n)));
        uLongf len = static_cast<uLongf>(out.size());
        compress2(out.data(), &len, static_cast<const Bytef*>(data), static_cast<uLong>(n), 6);
        total += len;
      };
      add(f.left.data(), f.left.size());
      add(f.right.data(), f.right.size());
      add(f.segmentation.data(), f.segmentation.size());
      add(f.depthMm.data(), f.depthMm.size() * sizeof(float));
      v.push_back(double(total));
    }
    return v;
  }();
  double sum = 0;
  for (int n = 0; n < count; ++n) sum += perFrame[std::size_t(n) % perFrame.size()];
  return sum;
}

}  // namespace fivrs::bench::record
