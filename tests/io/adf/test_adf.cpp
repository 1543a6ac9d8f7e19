// FIVRS/AMBF ADF volumes: the real ear3_171 stack loads with the right geometry and segments;
// export round-trips; damaged inputs get clear errors; every PNG colour type decodes to the exact
// RGBA values Qt's own codec shows.
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

#include "io/adf/AdfStorage.h"
#include "io/adf/PngRgba.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;

namespace {
const std::string kEar3 = std::string(FIVRS_SHARED_DATA_DIR) + "/fivrs-ear3-171/ADF/volume_171.yaml";

const Segment* findSegment(const Dataset& d, const std::string& name) {
  for (const Segment& s : d.segmentation->segments())
    if (s.name == name) return &s;
  return nullptr;
}

void writeText(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString()) << text;
}

std::string adfYaml(const std::string& path, int count, const std::string& dims = "{x: 0.004, y: 0.003, z: 0.002}") {
  return "volumes: [VOLUME v]\nVOLUME v:\n  name: v\n  dimensions: " + dims +
         "\n  images:\n    path: " + path + "\n    prefix: s\n    format: png\n    count: " + std::to_string(count) + "\n";
}
}  // namespace

class TestAdf : public QObject {
  Q_OBJECT
 private slots:
  void ear3LoadsWithFivrsGeometryAndNames() {
    const LoadResult r = readAdf(kEar3);
    QVERIFY2(r.ok(), r.error.c_str());
    QCOMPARE(r.format, std::string("adf-png"));
    const Dataset& d = *r.datasets.at(0);
    // labels.json beside the data: 171 x 171 x 169, spacing 0.287735 x 0.287735 x 0.286893 mm.
    QCOMPARE(d.geometry().dims, (Index3{171, 171, 169}));
    QVERIFY(qAbs(d.geometry().spacing[0] - 0.287735) < 1e-5);
    QVERIFY(qAbs(d.geometry().spacing[2] - 0.286893) < 1e-5);
    QVERIFY(d.segmentation->segments().size() >= 16);
    const auto counts = d.segmentation->voxelCounts();
    const auto& segs = d.segmentation->segments();
    // Counts measured independently over all slices (labels.json).
    const std::map<std::string, std::size_t> expected{{"Bone", 825395}, {"EAC", 57402}, {"TMJ", 41191},
                                                      {"ICA", 29193}, {"Incus", 552}, {"Malleus", 423}, {"Stapes", 82}};
    for (std::size_t s = 0; s < segs.size(); ++s)
      if (auto it = expected.find(segs[s].name); it != expected.end()) QCOMPARE(counts[s], it->second);
    const Segment* nerve = findSegment(d, "Facial_Nerve");
    QVERIFY(nerve && nerve->critical);
    QVERIFY(qAbs(nerve->color.r - 244 / 255.0) < 1e-9);
    QVERIFY(!findSegment(d, "Bone")->critical);
    QCOMPARE(findSegment(d, "Bone")->labelValue, 1);
    bool warned = false;
    for (const Warning& w : d.warnings) warned |= w.code == "no-geometry";
    QVERIFY(warned);
  }

  void exportRoundTripsNamesColoursAndVoxels() {
    QTemporaryDir dir;
    auto d = test::makeBoxesDataset();
    d->segmentation->segments()[1].color = d->segmentation->segments()[0].color;  // shared colour
    const std::string yaml = dir.filePath("boxes.yaml").toStdString();
    std::string error;
    QVERIFY2(writeAdf(*d, yaml, &error), error.c_str());
    const LoadResult r = readAdf(yaml);
    QVERIFY2(r.ok(), r.error.c_str());
    const Dataset& back = *r.datasets.at(0);
    QCOMPARE(back.geometry().dims, d->geometry().dims);
    for (int a = 0; a < 3; ++a) QVERIFY(qAbs(back.geometry().spacing[a] - d->geometry().spacing[a]) < 1e-6);
    QCOMPARE(back.segmentation->layer(0).bytes(), d->segmentation->layer(0).bytes());
    QCOMPARE(back.segmentation->segments().size(), std::size_t(2));
    QCOMPARE(back.segmentation->segments()[1].name, std::string("Facial nerve"));
    QCOMPARE(back.segmentation->segments()[1].labelValue, 2);
    QVERIFY(QFile::exists(dir.filePath("boxes_slices/plane11.png")));
    QVERIFY(!QFile::exists(dir.filePath("boxes_slices/plane12.png")));
  }

  // labels.json carries each segment's material, hardness and critical flag; what it says wins
  // over the defaults of the name (here "Bone" made soft and critical).
  void materialsRoundTripThroughLabelsJson() {
    QTemporaryDir dir;
    auto d = test::makeBoxesDataset();
    Segment& bone = d->segmentation->segments()[0];
    setTissueMaterial(bone, TissueMaterial::SoftTissue);
    bone.hardness = 0.7;
    bone.critical = true;
    const std::string yaml = dir.filePath("boxes.yaml").toStdString();
    std::string error;
    QVERIFY2(writeAdf(*d, yaml, &error), error.c_str());
    QFile json(dir.filePath("labels.json"));
    QVERIFY(json.open(QIODevice::ReadOnly));
    const QByteArray text = json.readAll();
    QVERIFY2(text.contains("\"material\": \"soft_tissue\"") && text.contains("\"material\": \"nerve\""), text.constData());
    const LoadResult r = readAdf(yaml);
    QVERIFY2(r.ok(), r.error.c_str());
    const Segment* back = findSegment(*r.datasets[0], "Bone");
    QVERIFY(back && back->material == TissueMaterial::SoftTissue && back->critical);
    QCOMPARE(back->hardness, 0.7);
    const Segment* nerve = findSegment(*r.datasets[0], "Facial nerve");
    QVERIFY(nerve && nerve->material == TissueMaterial::Nerve);
    QCOMPARE(nerve->hardness, defaultHardness(TissueMaterial::Nerve));

    // A material word no reader knows: the table is ignored with a warning that says which.
    QString broken = QString::fromUtf8(text).replace("\"soft_tissue\"", "\"granite\"");
    writeText(dir.filePath("labels.json"), broken.toStdString());
    const LoadResult bad = readAdf(yaml);
    QVERIFY2(bad.ok(), bad.error.c_str());
    bool warned = false;
    for (const Warning& w : bad.datasets[0]->warnings)
      warned |= w.code == "color-table" && w.message.find("granite") != std::string::npos;
    QVERIFY(warned);
  }

  // A stack painted with FIVRS colours and no labels.json: names from the built-in table, an
  // artefact colour (Chorda_Tympani's, its blue wrapped from 29 to 249) joins its structure, and
  // a colour of no structure is background with a warning, not a segment.
  void fivrsStackWithoutLabelsUsesTheBuiltInTable() {
    QTemporaryDir dir;
    QDir().mkpath(dir.filePath("img"));
    QImage slice(4, 3, QImage::Format_ARGB32);
    slice.fill(qRgba(255, 249, 219, 255));  // Bone
    slice.setPixel(0, 0, qRgba(151, 131, 29, 255));  // Chorda_Tympani
    slice.setPixel(1, 0, qRgba(150, 125, 249, 254));  // its artefact
    slice.setPixel(2, 0, qRgba(10, 20, 30, 255));  // nothing FIVRS paints
    slice.setPixel(3, 0, qRgba(0, 0, 0, 0));
    QVERIFY(slice.save(dir.filePath("img/s0.png")));
    writeText(dir.filePath("v.yaml"), adfYaml("./img/", 512));
    const LoadResult r = readAdf(dir.filePath("v.yaml").toStdString());
    QVERIFY2(r.ok(), r.error.c_str());
    const Dataset& d = *r.datasets[0];
    QCOMPARE(d.segmentation->segments().size(), std::size_t(2));
    const Segment* chorda = findSegment(d, "Chorda_Tympani");
    QVERIFY(chorda && chorda->material == TissueMaterial::Nerve && chorda->critical);
    QCOMPARE(findSegment(d, "Bone")->labelValue, 1);
    const uint8_t* labels = d.segmentation->layer(0).data<uint8_t>();
    QCOMPARE(int(labels[0]), chorda->labelValue);
    QCOMPARE(int(labels[1]), chorda->labelValue);
    QCOMPARE(int(labels[2]), 0);
    QCOMPARE(int(labels[4]), 1);
    bool unknown = false, builtIn = false;
    for (const Warning& w : d.warnings) {
      unknown |= w.code == "unknown-colors" && w.message.find("RGBA 10 20 30 255 (1 voxels)") != std::string::npos;
      builtIn |= w.code == "builtin-color-table";
    }
    QVERIFY(unknown && builtIn);
  }

  void countIsAnUpperBoundAndSlicesStopAtTheFirstGap() {
    QTemporaryDir dir;
    QDir().mkpath(dir.filePath("img"));
    QImage slice(4, 3, QImage::Format_ARGB32);
    slice.fill(qRgba(255, 0, 0, 255));
    for (int k : {0, 1, 3}) QVERIFY(slice.save(dir.filePath(QString("img/s%1.png").arg(k))));
    writeText(dir.filePath("v.yaml"), adfYaml("../" + QFileInfo(dir.path()).fileName().toStdString() + "/img/", 512));
    const LoadResult r = readAdf(dir.filePath("v.yaml").toStdString());
    QVERIFY2(r.ok(), r.error.c_str());
    QCOMPARE(r.datasets[0]->geometry().dims, (Index3{4, 3, 2}));
    QCOMPARE(r.datasets[0]->segmentation->segments().size(), std::size_t(1));
    QCOMPARE(r.datasets[0]->segmentation->segments()[0].name, std::string("Segment_ff0000"));
  }

  void damagedInputsGetClearErrors() {
    QTemporaryDir dir;
    const std::string y = dir.filePath("bad.yaml").toStdString();
    writeText(QString::fromStdString(y), "volumes: [VOLUME v]\n");
    LoadResult r = readAdf(y);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.find(y) != std::string::npos && r.error.find("no such block") != std::string::npos, r.error.c_str());
    writeText(QString::fromStdString(y), "{{{ not yaml");
    r = readAdf(y);
    QVERIFY(!r.ok() && r.error.find(y) == 0);
    writeText(QString::fromStdString(y), adfYaml("./nothing/", 10));
    r = readAdf(y);
    QVERIFY2(!r.ok() && r.error.find("no slice images") != std::string::npos, r.error.c_str());
    writeText(QString::fromStdString(y), adfYaml("./", 10, "{x: -1, y: 0.003, z: 0.002}"));
    r = readAdf(y);
    QVERIFY2(!r.ok() && r.error.find("dimensions") != std::string::npos, r.error.c_str());
    // Slices of different sizes.
    QImage a(4, 3, QImage::Format_ARGB32), b(5, 3, QImage::Format_ARGB32);
    a.fill(0);
    b.fill(0);
    QVERIFY(a.save(dir.filePath("s0.png")) && b.save(dir.filePath("s1.png")));
    writeText(QString::fromStdString(y), adfYaml("./", 10));
    r = readAdf(y);
    QVERIFY2(!r.ok() && r.error.find("s1.png") != std::string::npos, r.error.c_str());
    // Not an image at all.
    writeText(dir.filePath("s0.png"), "garbage");
    r = readAdf(y);
    QVERIFY2(!r.ok() && r.error.find("s0.png") != std::string::npos, r.error.c_str());
  }
  // libpng decodes every colour type to the values Qt's PNG codec shows (exactly: a colour is a
  // segment). 16-bit samples are multiples of 257, as an 8-bit label stack saved at 16 bits is.
  void everyPngColourTypeDecodesExactly() {
    QTemporaryDir dir;
    const int w = 7, h = 5;
    QImage argb(w, h, QImage::Format_ARGB32);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) argb.setPixel(i, j, qRgba(37 * i, 51 * j, (i * j * 29) % 256, (i + j) % 3 == 0 ? 0 : 40 * j + 50));
    QImage palette(w, h, QImage::Format_Indexed8);
    palette.setColorCount(3);
    palette.setColor(0, qRgba(0, 0, 0, 0));
    palette.setColor(1, qRgb(233, 214, 107));
    palette.setColor(2, qRgba(120, 5, 200, 128));
    QImage grey16(w, h, QImage::Format_Grayscale16);
    QImage mono(w, h, QImage::Format_Mono);
    mono.setColorCount(2);
    mono.setColor(0, qRgb(255, 255, 255));
    mono.setColor(1, qRgb(0, 0, 0));
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        palette.setPixel(i, j, uint((i + j) % 3));
        reinterpret_cast<quint16*>(grey16.scanLine(j))[i] = quint16(257 * ((i * 40 + j * 7) % 256));
        mono.setPixel(i, j, uint((i ^ j) & 1));
      }
    const QList<QPair<QString, QImage>> images{
        {"argb", argb},
        {"rgb", argb.convertToFormat(QImage::Format_RGB32)},
        {"grey", argb.convertToFormat(QImage::Format_Grayscale8)},
        {"grey16", grey16},
        {"rgba64", argb.convertToFormat(QImage::Format_RGBA64)},
        {"palette", palette},
        {"mono", mono}};
    for (const auto& [name, image] : images) {
      const QString file = dir.filePath(name + ".png");
      QVERIFY(image.save(file, "PNG"));
      const QImage shown = QImage(file).convertToFormat(QImage::Format_ARGB32);
      QVERIFY(!shown.isNull());
      RgbaImage decoded;
      std::string error;
      QVERIFY2(readPngRgba(file.toStdString(), &decoded, &error), error.c_str());
      QCOMPARE(decoded.width, w);
      QCOMPARE(decoded.height, h);
      int width = 0, height = 0;
      QVERIFY(readPngSize(file.toStdString(), &width, &height, &error));
      QCOMPARE(width, w);
      QCOMPARE(height, h);
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          const QRgb q = shown.pixel(i, j);
          const uint8_t* p = decoded.row(j) + 4 * i;
          if (p[0] != qRed(q) || p[1] != qGreen(q) || p[2] != qBlue(q) || p[3] != qAlpha(q))
            QFAIL(qPrintable(QString("%1 (%2, %3): libpng %4 %5 %6 %7, Qt %8 %9 %10 %11").arg(name).arg(i).arg(j)
                                 .arg(p[0]).arg(p[1]).arg(p[2]).arg(p[3]).arg(qRed(q)).arg(qGreen(q)).arg(qBlue(q)).arg(qAlpha(q))));
        }
    }
    // Written RGBA comes back as it was, through both codecs.
    RgbaImage written;
    written.width = w;
    written.height = h;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const QRgb c = argb.pixel(i, j);
        const uint8_t rgba[4] = {uint8_t(qRed(c)), uint8_t(qGreen(c)), uint8_t(qBlue(c)), uint8_t(qAlpha(c))};
        written.pixels.insert(written.pixels.end(), rgba, rgba + 4);
      }
    const std::string out = dir.filePath("written.png").toStdString();
    std::string error;
    QVERIFY2(writePngRgba(out, written, &error), error.c_str());
    RgbaImage back;
    QVERIFY(readPngRgba(out, &back, &error));
    QVERIFY(back.pixels == written.pixels);
    QCOMPARE(QImage(QString::fromStdString(out)).convertToFormat(QImage::Format_ARGB32), argb);
    // A truncated file and a folder that does not exist say which file.
    {
      std::ifstream in(out, std::ios::binary);
      std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::ofstream(dir.filePath("cut.png").toStdString(), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    QVERIFY(!readPngRgba(dir.filePath("cut.png").toStdString(), &back, &error));
    QVERIFY2(error.find("cut.png") != std::string::npos && error.find("decode") != std::string::npos, error.c_str());
    QVERIFY(!writePngRgba(dir.filePath("no/such/folder.png").toStdString(), written, &error));
    QVERIFY2(error.find("folder.png") != std::string::npos, error.c_str());
  }
};

QTEST_GUILESS_MAIN(TestAdf)
#include "test_adf.moc"
