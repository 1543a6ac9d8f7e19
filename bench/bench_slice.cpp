// slice_redraw_ms_512: one slice-view redraw (slice pixels + paint) while scrolling a 512^2 slice.
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>

#include "Benchmark.h"
#include "model/Document.h"
#include "widgets/SliceView.h"

namespace fivrs::bench {
namespace {

std::shared_ptr<Dataset> make512Dataset() {
  ImageGeometry g;
  g.dims = {512, 512, 48};
  g.spacing = {0.1, 0.1, 0.1};
  auto d = std::make_shared<Dataset>();
  d->name = d->id = "bench-512";
  d->modality = "CT";
  d->image = std::make_shared<Volume>(g, ScalarType::Int16);
  d->segmentation = std::make_shared<Segmentation>(g, 1);
  int16_t* ct = d->image->data<int16_t>();
  uint8_t* lab = d->segmentation->layer(0).data<uint8_t>();
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t n = g.linearIndex(i, j, k);
        const int di = i - 256, dj = j - 256;
        const int r2 = di * di + dj * dj;
        ct[n] = static_cast<int16_t>(r2 < 200 * 200 ? 1200 - (i ^ j) % 200 : -1000);
        lab[n] = r2 < 60 * 60 ? 2 : r2 < 200 * 200 ? 1 : 0;
      }
  Segment bone;
  bone.name = "Bone"; bone.labelValue = 1; bone.color = {1.0, 0.98, 0.86};
  Segment nerve;
  nerve.name = "Facial_Nerve"; nerve.labelValue = 2; nerve.color = {0.96, 0.84, 0.19};
  d->segmentation->segments() = {bone, nerve};
  return d;
}

Figure sliceRedraw512() {
  Document doc;
  doc.addDataset(make512Dataset());
  SliceView view(&doc, SliceOrientation::Axial);
  view.resize(512, 540);
  view.canvas()->resize(512, 512);
  QImage target(512, 512, QImage::Format_ARGB32_Premultiplied);
  std::vector<double> ms;
  for (int step = 0; step < 96; ++step) {
    QElapsedTimer t;
    t.start();
    view.setSliceIndex(step % 48);  // re-renders the slice pixels
    QPainter p(&target);
    view.canvas()->render(&p);
    p.end();
    ms.push_back(t.nsecsElapsed() / 1e6);
  }
  return {median(ms), "ms", "lower",
          QString("median of 96 axial scroll steps on a 512x512x48 int16 CT with a label overlay (fill + "
                  "outline): window/level, overlay and paint of a 512x512 canvas; p95 %1 ms").arg(percentile(ms, 95), 0, 'f', 2)};
}

const Register reg("slice_redraw_ms_512", sliceRedraw512);

}  // namespace
}  // namespace fivrs::bench
