// The 3D view in HMD mode (View3DWidget::setHeadset) under Xvfb + llvmpipe, on the demo anatomy:
// two lens-distorted eye images side by side with dark corners, the anatomy, the drill and the
// warning text in both eyes, the crosshair and orientation marker gone, and the normal view back
// exactly as it was.
//
// FIVRS_TEST_ARTIFACTS=<dir> keeps the frames (view3d_hmd_demo.png is the HMD frame of the demo).
#include <QDir>
#include <QTest>

#include <algorithm>
#include <cmath>

#include "ImageCompare.h"
#include "io/DataSource.h"
#include "support/GuiTestMain.h"
#include "render/HeadsetProfile.h"
#include "vtk_ext/HmdDistortionPass.h"
#include "widgets/View3DWidget.h"
#include "widgets/VtkBridgeWidget.h"

using namespace fivrs;

namespace {

constexpr int kW = 1260, kH = 700;  // two 630x700 eyes of the Vive Pro's 0.9 aspect

void keep(const QImage& img, const char* name) {
  const QString dir = qEnvironmentVariable("FIVRS_TEST_ARTIFACTS");
  if (!dir.isEmpty()) img.save(QDir(dir).filePath(QString("view3d_hmd_%1.png").arg(name)));
}

int maxDiff(QRgb a, QRgb b) {
  return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

// Pixels of [x0, x0 + w) that differ from the reference by more than 30.
int changed(const QImage& a, const QImage& b, int x0, int w) {
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = x0; x < x0 + w; ++x) n += maxDiff(a.pixel(x, y), b.pixel(x, y)) > 30;
  return n;
}

bool dark(QRgb c) { return qRed(c) < 8 && qGreen(c) < 8 && qBlue(c) < 8; }

}  // namespace

class TestView3DHmd : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<View3DWidget> view_;
  std::shared_ptr<const Dataset> demo_;
  HeadsetProfile vive_;

 private slots:
  void initTestCase() {
    QVERIFY(HeadsetProfile::preset("vive-pro", &vive_));
    const LoadResult loaded = loadDataSource("demo:temporal-bone");
    QVERIFY(loaded.ok());
    demo_ = loaded.datasets.front();
    view_ = std::make_unique<View3DWidget>();
    view_->setRememberSettings(false);
    view_->resize(kW, kH);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    QTRY_COMPARE(view_->bridge()->size(), QSize(kW, kH));
  }

  void headsetBeforeShownIsHarmless() {
    View3DWidget hidden;
    hidden.setHeadset(&vive_);
    QVERIFY(hidden.headset() && hidden.hmdPass());
    hidden.setHeadset(nullptr);
    QVERIFY(!hidden.headset() && !hidden.hmdPass());
    QVERIFY(hidden.hmdError().isEmpty());
  }

  void demoAnatomyInBothEyes() {
    view_->setHeadset(&vive_);
    const QImage empty = view_->grabRendered();  // no data set yet: background only
    view_->setDataset(demo_);
    const QImage frame = view_->grabRendered();
    keep(frame, "demo");
    QVERIFY2(view_->hmdError().isEmpty(), qPrintable(view_->hmdError()));
    QVERIFY(view_->headset() && view_->headset()->name == "vive-pro");
    QCOMPARE(frame.size(), QSize(kW, kH));
    const auto l = HmdDistortionPass::layout(vive_, frame.width(), frame.height());
    QCOMPARE(2 * l.eyeWidth, frame.width());
    // The corners of both eye images are black.
    for (int x : {1, l.eyeWidth - 2, l.eyeWidth + 1, kW - 2})
      for (int y : {1, kH - 2})
        QVERIFY2(dark(frame.pixel(x, y)), qPrintable(QString("corner %1,%2 not dark").arg(x).arg(y)));
    // The anatomy shows in each eye, and the eyes differ (parallax).
    const int left = changed(frame, empty, 0, l.eyeWidth), right = changed(frame, empty, l.eyeWidth, l.eyeWidth);
    qInfo("anatomy: %d px in the left eye, %d px in the right", left, right);
    QVERIFY(left > 3000 && right > 3000);
    const QImage leftEye = frame.copy(0, 0, l.eyeWidth, kH), rightEye = frame.copy(l.eyeWidth, 0, l.eyeWidth, kH);
    QVERIFY(test::compareImages(leftEye, rightEye).fractionDiffering > 0.002);
  }

  void drillAndWarningTextInBothEyes() {
    view_->setHeadset(&vive_);
    view_->setDataset(demo_);
    const QImage before = view_->grabRendered();
    view_->setDrill({0, -15, 5}, {0, -1, 0.3}, 5.0, false, true, false);
    view_->setOverlayText("Facial nerve within 1 mm");
    const QImage after = view_->grabRendered();
    keep(after, "drill_text");
    const auto l = HmdDistortionPass::layout(vive_, kW, kH);
    const int left = changed(after, before, 0, l.eyeWidth), right = changed(after, before, l.eyeWidth, l.eyeWidth);
    qInfo("drill and text: %d px changed in the left eye, %d in the right", left, right);
    QVERIFY(left > 400 && right > 400);
    // The text is red on a dark box: look for it in the upper middle of each eye.
    for (int eye = 0; eye < 2; ++eye) {
      int red = 0;
      for (int y = 0; y < kH / 2; ++y)
        for (int x = eye * l.eyeWidth + l.eyeWidth / 4; x < eye * l.eyeWidth + 3 * l.eyeWidth / 4; ++x) {
          const QRgb c = after.pixel(x, y);
          red += qRed(c) > 150 && qGreen(c) < 110 && qBlue(c) < 110;
        }
      QVERIFY2(red > 50, qPrintable(QString("eye %1: %2 red text pixels").arg(eye).arg(red)));
    }
    view_->hideDrill();
    view_->setOverlayText("");
  }

  void crosshairAndMarkerHidden() {
    view_->setHeadset(&vive_);
    view_->setDataset(demo_);
    view_->setCrosshairVisible(false);
    const QImage without = view_->grabRendered();
    view_->setCrosshair({0, 0, 0});
    const QImage with = view_->grabRendered();
    QCOMPARE(test::compareImages(with, without).maxChannelDiff, 0);
    view_->setCrosshairVisible(false);
  }

  void normalViewComesBack() {
    view_->setHeadset(nullptr);
    view_->setDataset(demo_);
    view_->setCrosshair({0, 0, 0});
    view_->setOverlayText("warning");
    const QImage normal = view_->grabRendered();
    view_->setHeadset(&vive_);
    const QImage hmd = view_->grabRendered();
    QVERIFY(test::compareImages(hmd, normal).fractionDiffering > 0.1);
    view_->setHeadset(nullptr);
    QVERIFY(!view_->headset());
    const QImage again = view_->grabRendered();
    keep(again, "normal_again");
    const auto d = test::compareImages(again, normal);
    QVERIFY2(d.maxChannelDiff == 0, qPrintable(QString("normal view changed: max %1").arg(d.maxChannelDiff)));
    // Switching profiles in HMD mode takes effect.
    HeadsetProfile generic;
    HeadsetProfile::preset("generic", &generic);
    view_->setHeadset(&vive_);
    const QImage vive = view_->grabRendered();
    view_->setHeadset(&generic);
    QCOMPARE(view_->headset()->name, std::string("generic"));
    QVERIFY(test::compareImages(view_->grabRendered(), vive).fractionDiffering > 0.05);
    view_->setHeadset(nullptr);
    view_->setOverlayText("");
  }
};

FIVRS_GUI_TEST_MAIN(TestView3DHmd)
#include "test_view3d_hmd.moc"
