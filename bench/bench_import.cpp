// Scan import figures (issue #3), each a ratio against a peer measured in the same run:
//   dicom_load_ratio_vs_dcm2niix  our DICOM series load / dcm2niix converting the same series
//   segnrrd_load_ratio_vs_zlib    our 512^3 seg.nrrd load / plain zlib inflate of its payload
//   import_peak_memory_ratio      peak RSS increase loading a 512^3 int16 CT NRRD / its voxel bytes
// The memory figure is measured in a child process (fivrs-bench --measure-load PATH, see
// measureLoadPeak below) so that what this process has allocated does not count.
#include <zlib.h>

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "Benchmark.h"
#include "io/DataSource.h"
#include "io/nrrd/NrrdWriter.h"

namespace fivrs::bench {

namespace {
// "VmHWM:  123 kB" -> bytes, from /proc/self/status (nullopt where it cannot be read).
std::optional<std::uint64_t> procStatusBytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while (std::getline(in, line))
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':')
      return std::stoull(line.substr(n + 1)) * 1024;
  return std::nullopt;
}
}  // namespace

// The hidden child mode `fivrs-bench --measure-load PATH` (main.cpp): loads PATH through
// loadDataSource and prints "peak-increase-bytes N voxel-bytes M" on stdout, N being the peak
// resident set during the load minus the resident set just before it. The peak is reset first
// (writing 5 to /proc/self/clear_refs) so start-up allocations cannot be the peak. Exit 0/2.
int measureLoadPeak(const char* path) {
  const auto before = procStatusBytes("VmRSS");
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
  const LoadResult r = loadDataSource(path);
  const auto peak = procStatusBytes("VmHWM");
  if (!r.ok() || !before || !peak) {
    std::cerr << "error: " << (r.ok() ? std::string("cannot read /proc/self/status") : r.error) << "\n";
    return 2;
  }
  std::uint64_t voxelBytes = 0;
  for (const auto& d : r.datasets) voxelBytes += d->image->bytes().size();
  std::cout << "peak-increase-bytes " << (*peak > *before ? *peak - *before : 0) << " voxel-bytes " << voxelBytes << "\n";
  return 0;
}

// ../shared/data beside the project (the binary is in <project>/<build>/bin), or $FIVRS_SHARED_DATA_DIR.
QString sharedData(const QString& relative) {
  QStringList roots{qEnvironmentVariable("FIVRS_SHARED_DATA_DIR")};
  const QDir bin(QCoreApplication::applicationDirPath());
  roots << bin.absoluteFilePath("../../../shared/data") << bin.absoluteFilePath("../../shared/data");
  for (const QString& root : roots)
    if (!root.isEmpty() && QFileInfo::exists(root + "/" + relative)) return QDir::cleanPath(root + "/" + relative);
  return {};
}

namespace {

double msSince(const QElapsedTimer& t) { return t.nsecsElapsed() / 1e6; }

// ---------------------------------------------------------------------------------------------

Figure dicomLoadRatio() {
  Figure f{std::nullopt, "ratio", "lower", ""};
  const QString dir = sharedData("dicom-mr-series");
  if (dir.isEmpty()) {
    f.note = "not measured: shared/data/dicom-mr-series is missing (set FIVRS_SHARED_DATA_DIR)";
    return f;
  }
  const std::string path = dir.toStdString();
  // Warm-up: DCMTK loads its data dictionary once per process, and the files get into the page
  // cache; neither is counted.
  const LoadResult warm = loadDataSource(path);
  if (!warm.ok()) {
    f.note = "not measured: loading " + dir + " failed: " + QString::fromStdString(warm.error);
    return f;
  }
  const int runs = 7;
  std::vector<double> ours;
  for (int n = 0; n < runs; ++n) {
    QElapsedTimer t;
    t.start();
    const LoadResult r = loadDataSource(path);
    ours.push_back(msSince(t));
    if (!r.ok()) {
      f.note = "not measured: loading " + dir + " failed: " + QString::fromStdString(r.error);
      return f;
    }
  }
  const auto& vol = *warm.datasets.front()->image;
  const auto& dims = vol.geometry().dims;
  const QString what = QString("%1 files, %2x%3x%4 %5").arg(QDir(dir).entryList(QDir::Files).size())
                           .arg(dims[0]).arg(dims[1]).arg(dims[2]).arg(scalarTypeName(vol.scalarType()));
  const QString dcm2niix = QStandardPaths::findExecutable("dcm2niix");
  if (dcm2niix.isEmpty()) {
    f.note = QString("not measured: dcm2niix is not installed (apt-get install dcm2niix; scripts/install-deps.sh "
                     "lists it); our load of dicom-mr-series (%1) alone: median %2 ms").arg(what).arg(median(ours), 0, 'f', 1);
    return f;
  }
  std::vector<double> peer;
  for (int n = 0; n < runs + 1; ++n) {  // the first run warms dcm2niix's binary up, not counted
    QTemporaryDir out;  // a fresh folder each run: dcm2niix never has to rename around an old file
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    QElapsedTimer t;
    t.start();
    p.start(dcm2niix, {"-o", out.path(), "-f", "out", "-z", "n", dir});
    const bool finished = p.waitForFinished(60000);
    const double ms = msSince(t);
    if (!finished || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0 || !QFile::exists(out.path() + "/out.nii")) {
      if (!finished) p.kill();
      f.note = "not measured: dcm2niix failed on " + dir + ": " + QString::fromLocal8Bit(p.readAll()).right(300);
      return f;
    }
    if (n > 0) peer.push_back(ms);
  }
  const double a = median(ours), b = median(peer);
  f.value = a / b;
  f.note = QString("median of %1 in-process loads of dicom-mr-series (%2) through loadDataSource, after one "
                   "warm-up load so DCMTK's one-time dictionary load and the page cache are not counted: %3 ms; "
                   "divided by the median of %1 runs of 'dcm2niix -o TMP -f out -z n DIR' (after one warm-up run): "
                   "%4 ms wall time, which includes its process start and writing the uncompressed NIfTI file "
                   "(and its JSON sidecar) it converts to")
               .arg(runs).arg(what).arg(a, 0, 'f', 1).arg(b, 0, 'f', 1);
  return f;
}

// ---------------------------------------------------------------------------------------------
constexpr int kN = 512;

ImageGeometry grid512(double spacing) {
  ImageGeometry g;
  g.dims = {kN, kN, kN};
  g.spacing = {spacing, spacing, spacing};
  g.origin = {-25.6, -25.6, -25.6};
  return g;
}

// A labelmap with a few overlapping-free structures: two spheres, a box and a thin tube.
Dataset makeSegDataset() {
  const ImageGeometry g = grid512(0.1);
  Dataset d;
  d.name = d.id = "bench-seg";
  d.modality = "SEG";
  d.segmentation = std::make_shared<Segmentation>(g, 1);
  std::uint8_t* lab = d.segmentation->layer(0).data<std::uint8_t>();
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const int a = i - 256, b = j - 256, c = k - 256;
        const int e = i - 380, f = j - 150, h = k - 300;
        std::uint8_t v = 0;
        if (a * a + b * b + c * c < 200 * 200) v = 1;                                  // bone
        if (e * e + f * f + h * h < 60 * 60) v = 2;                                     // cochlea
        if (i >= 100 && i < 220 && j >= 300 && j < 420 && k >= 80 && k < 160) v = 3;  // sinus
        if ((i - 250) * (i - 250) + (j - 260) * (j - 260) < 6 * 6 && k > 100 && k < 420) v = 4;  // nerve
        lab[g.linearIndex(i, j, k)] = v;
      }
  const char* names[] = {"Bone", "Cochlea", "Sigmoid_Sinus", "Facial_Nerve"};
  for (int s = 0; s < 4; ++s) {
    Segment seg;
    seg.id = "Segment_" + std::to_string(s + 1);
    seg.name = names[s];
    seg.labelValue = s + 1;
    seg.color = {0.2 * (s + 1), 0.9 - 0.2 * s, 0.5};
    d.segmentation->segments().push_back(seg);
  }
  d.image = std::make_shared<Volume>(d.segmentation->layer(0));
  return d;
}

// Inflates the gzip payload after the NRRD header of `file` into `out` (exactly out.size() bytes).
bool zlibInflate(const std::vector<std::uint8_t>& file, std::vector<std::uint8_t>& out) {
  const char* sep = "\n\n";
  const auto it = std::search(file.begin(), file.end(), sep, sep + 2);
  if (it == file.end()) return false;
  const std::size_t at = static_cast<std::size_t>(it - file.begin()) + 2;
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) return false;  // gzip or zlib header
  z.next_in = const_cast<Bytef*>(file.data() + at);
  z.next_out = out.data();
  std::size_t inLeft = file.size() - at, outLeft = out.size();
  int st = Z_OK;
  while (st == Z_OK) {  // uInt chunks: 134 MB fits, but stay correct for any size
    const uInt inChunk = static_cast<uInt>(std::min<std::size_t>(inLeft, 1u << 30));
    const uInt outChunk = static_cast<uInt>(std::min<std::size_t>(outLeft, 1u << 30));
    z.avail_in = inChunk;
    z.avail_out = outChunk;
    st = inflate(&z, Z_NO_FLUSH);
    inLeft -= inChunk - z.avail_in;
    outLeft -= outChunk - z.avail_out;
    if (st == Z_BUF_ERROR && (inLeft == 0 || outLeft == 0)) break;
    if (st == Z_OK && inChunk == z.avail_in && outChunk == z.avail_out) break;
  }
  inflateEnd(&z);
  return st == Z_STREAM_END && outLeft == 0;
}

std::vector<std::uint8_t> readWholeFile(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  std::vector<std::uint8_t> data(static_cast<std::size_t>(f.size()));
  if (f.read(reinterpret_cast<char*>(data.data()), f.size()) != f.size()) return {};
  return data;
}

Figure segNrrdLoadRatio() {
  Figure f{std::nullopt, "ratio", "lower", ""};
  QTemporaryDir tmp;
  const QString path = tmp.path() + "/bench.seg.nrrd";
  std::string error;
  {
    const Dataset d = makeSegDataset();
    if (!writeSegNrrd(d, path.toStdString(), &error)) {
      f.note = "not measured: writing the 512^3 seg.nrrd failed: " + QString::fromStdString(error);
      return f;
    }
  }
  const std::size_t voxels = std::size_t(kN) * kN * kN;
  std::vector<double> ours, peer;
  std::vector<std::uint8_t> out(voxels, 1);  // preallocated and touched: the peer pays no page faults
  for (int run = 0; run < 3; ++run) {  // alternating, so both see the same machine load
    QElapsedTimer t;
    t.start();
    {
      const LoadResult r = loadDataSource(path.toStdString());
      ours.push_back(msSince(t));
      if (!r.ok() || r.datasets.front()->image->bytes().size() != voxels) {
        f.note = "not measured: loading the 512^3 seg.nrrd failed: " + QString::fromStdString(r.error);
        return f;
      }
    }
    t.start();
    const std::vector<std::uint8_t> file = readWholeFile(path);
    const bool ok = zlibInflate(file, out);
    peer.push_back(msSince(t));
    if (!ok) {
      f.note = "not measured: zlib could not inflate the payload of " + path;
      return f;
    }
  }
  const double a = median(ours), b = median(peer);
  f.value = a / b;
  f.note = QString("median of 3 loads (loadDataSource -> readNrrd) of a 512^3 uint8 gzip seg.nrrd with 4 segments "
                   "(spheres, box, tube; %1 MB compressed, written by writeSegNrrd): %2 ms, including the segment "
                   "table, the image (which is layer 0, one buffer) and mapping 134 MB of fresh memory (done by a "
                   "second thread while inflating); divided by the median of 3 runs, alternating with ours, of "
                   "plain zlib (%3) reading the same file and inflating its payload into a preallocated, already "
                   "touched 134 MB buffer on one thread: %4 ms")
               .arg(QFileInfo(path).size() / 1e6, 0, 'f', 1).arg(a, 0, 'f', 1).arg(zlibVersion()).arg(b, 0, 'f', 1);
  return f;
}

// ---------------------------------------------------------------------------------------------
Figure importPeakMemoryRatio() {
  Figure f{std::nullopt, "ratio", "lower", ""};
  QTemporaryDir tmp;
  const QString path = tmp.path() + "/ct512.nrrd";
  {
    // A CT-like int16 volume: air, soft tissue, a bone shell, some texture so gzip has work.
    const ImageGeometry g = grid512(0.2);
    Volume ct(g, ScalarType::Int16);
    std::int16_t* p = ct.data<std::int16_t>();
    for (int k = 0; k < kN; ++k)
      for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) {
          const int a = i - 256, b = j - 256, c = k - 256;
          const int r2 = a * a + b * b + c * c;
          const int v = r2 > 230 * 230 ? -1000 : r2 > 200 * 200 ? 1200 + ((i ^ j ^ k) & 63) : 40 + ((i + 3 * j + 7 * k) & 31);
          p[g.linearIndex(i, j, k)] = static_cast<std::int16_t>(v);
        }
    std::string error;
    if (!writeNrrd(ct, path.toStdString(), &error)) {
      f.note = "not measured: writing the 512^3 CT NRRD failed: " + QString::fromStdString(error);
      return f;
    }
  }
  QProcess p;
  p.start(QCoreApplication::applicationFilePath(), {"--measure-load", path});
  if (!p.waitForFinished(300000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    p.kill();
    f.note = "not measured: the child load failed: " + QString::fromLocal8Bit(p.readAllStandardError()).right(300);
    return f;
  }
  const QStringList words = QString::fromLocal8Bit(p.readAllStandardOutput()).split(' ', Qt::SkipEmptyParts);
  if (words.size() < 4 || words[0] != "peak-increase-bytes") {
    f.note = "not measured: unexpected child output";
    return f;
  }
  const double peak = words[1].toDouble(), voxelBytes = words[3].trimmed().toDouble();
  if (!(voxelBytes > 0)) {
    f.note = "not measured: the child loaded no voxels";
    return f;
  }
  f.value = peak / voxelBytes;
  f.note = QString("peak resident memory increase (VmHWM after minus VmRSS before, /proc/self/status) of a child "
                   "process (fivrs-bench --measure-load) loading a 512^3 int16 gzip NRRD (%1 MB on disk) through "
                   "loadDataSource: %2 MB, divided by its voxel bytes (%3 MB)")
               .arg(QFileInfo(path).size() / 1e6, 0, 'f', 1).arg(peak / 1e6, 0, 'f', 1).arg(voxelBytes / 1e6, 0, 'f', 1);
  return f;
}

const Register regDicom("dicom_load_ratio_vs_dcm2niix", dicomLoadRatio, Needs::Nothing);
const Register regSeg("segnrrd_load_ratio_vs_zlib", segNrrdLoadRatio, Needs::Nothing);
const Register regMem("import_peak_memory_ratio", importPeakMemoryRatio, Needs::Nothing);

}  // namespace
}  // namespace fivrs::bench
