// The one registry of file formats: endings pick the format (longest first, any case), DICOM is
// recognised by content, every writable format writes and reads back through loadDataSource with
// its INTERFACES.md name, and the dialogs' patterns and the messages come from the same entries.
#include <QTemporaryDir>
#include <QtTest>

#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/FileFormats.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;

namespace {
const std::string kData = FIVRS_SHARED_DATA_DIR;

QString nameFor(const std::string& path, bool writing = false) {
  const FileFormat* f = writing ? formatForWriting(path) : formatForReading(path);
  return f ? QString::fromStdString(f->name) : QString();
}
}  // namespace

class TestFileFormats : public QObject {
  Q_OBJECT
 private slots:
  void endingsPickTheFormat() {
    QCOMPARE(nameFor("a/b/heart.seg.nrrd"), QString("seg.nrrd"));
    QCOMPARE(nameFor("HEART.SEG.NRRD"), QString("seg.nrrd"));
    QCOMPARE(nameFor("ct.nrrd"), QString("nrrd"));
    QCOMPARE(nameFor("ct.nhdr"), QString("nrrd"));
    QCOMPARE(nameFor("t1.nii.gz"), QString("nifti"));
    QCOMPARE(nameFor("t1.NII"), QString("nifti"));
    QCOMPARE(nameFor("volume_171.yaml"), QString("adf-png"));
    QCOMPARE(nameFor("v.yml"), QString("adf-png"));
    QCOMPARE(nameFor("notes.txt"), QString());
    // Writing: .nhdr is read only.
    QCOMPARE(nameFor("ct.nhdr", true), QString());
    QCOMPARE(nameFor("out.seg.nrrd", true), QString("seg.nrrd"));
    QCOMPARE(nameFor("out.nii.gz", true), QString("nifti"));
  }

  void dicomIsRecognisedByContent() {
    QCOMPARE(nameFor(kData + "/dicom-mr-series"), QString("dicom"));
    QCOMPARE(nameFor(kData + "/dicom-mr-series/brain_001.dcm"), QString("dicom"));
    QCOMPARE(nameFor(kData + "/README.md"), QString());
  }

  void everyWritableFormatRoundTrips() {
    QTemporaryDir dir;
    const auto boxes = test::makeBoxesDataset();
    int written = 0;
    for (const FileFormat& f : fileFormats())
      for (const std::string& ending : f.writeEndings) {
        const std::string path = dir.filePath(QString::fromStdString("out" + ending)).toStdString();
        std::string error;
        QVERIFY2(writeDataset(*boxes, path, &error), error.c_str());
        const LoadResult back = loadDataSource(path);
        QVERIFY2(back.ok(), back.error.c_str());
        QCOMPARE(QString::fromStdString(back.format), QString::fromStdString(f.name));
        const Dataset& d = *back.datasets.front();
        QCOMPARE(d.image->geometry().dims, boxes->image->geometry().dims);
        if (f.writes == FormatContents::Segmentation) QCOMPARE(d.segmentation->segments().size(), std::size_t(2));
        ++written;
      }
    QCOMPARE(written, 6);  // .seg.nrrd .nrrd .nii.gz .nii .yaml .yml
  }

  void messagesAndDialogsComeFromTheRegistry() {
    auto image = test::makeBoxesDataset();
    image->segmentation.reset();
    std::string error;
    QVERIFY(!writeDataset(*image, "/tmp/x.seg.nrrd", &error));
    QVERIFY2(error.find("no segmentation to write as 3D Slicer segmentation") != std::string::npos &&
                 error.find(".nrrd, .nii.gz, .nii") != std::string::npos,
             error.c_str());
    QVERIFY(!writeDataset(*image, "/tmp/x.png", &error));
    QVERIFY2(error.find("end it with one of .seg.nrrd, .nrrd, .nii.gz, .nii, .yaml, .yml") != std::string::npos,
             error.c_str());
    const LoadResult r = loadDataSource(kData + "/README.md");
    QVERIFY2(r.error.find("(.seg.nrrd, .nrrd, .nhdr, .nii.gz, .nii, .yaml, .yml, DICOM)") != std::string::npos,
             r.error.c_str());
    QCOMPARE(QString::fromStdString(readablePatterns()),
             QString("*.seg.nrrd *.nrrd *.nhdr *.nii.gz *.nii *.yaml *.yml *.dcm DICOMDIR"));
    QCOMPARE(QString::fromStdString(readablePatterns(true)), QString("*.seg.nrrd *.nrrd *.nhdr *.yaml *.yml *.dcm DICOMDIR"));
    QCOMPARE(QString::fromStdString(writeFilters(FormatContents::Segmentation)),
             QString("3D Slicer segmentation (*.seg.nrrd);;FIVRS/AMBF volume (*.yaml *.yml)"));
  }
};

QTEST_GUILESS_MAIN(TestFileFormats)
#include "test_file_formats.moc"
