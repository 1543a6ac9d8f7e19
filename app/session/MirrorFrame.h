#pragma once
// The instructor's live mirror: frames travel from fivrs-session to the workstation through one
// shared-memory segment (QSharedMemory, named by the workstation), never through files or the
// socket; the socket only says "frame n is there" (mirror_frame). The segment holds a small
// header and one RGB888 frame; writer and reader take the segment's lock for the copy only, so
// neither waits for the other longer than a memcpy of the frame.
#include <QByteArray>
#include <QtGlobal>
#include <QSharedMemory>
#include <QString>

#include <cstdint>

namespace fivrs::session {

struct MirrorImage {
  int width = 0, height = 0;
  QByteArray rgb;     // width * height * 3 bytes, top row first
  uint64_t seq = 0;   // frames written so far, from 1
  double timeS = 0;   // the session's clock when the frame was taken
  qint64 wallMs = 0;  // and the wall clock (ms since the epoch): the same machine's, so the
                      // reader's own clock gives the mirror's delay
};

// The session's side.
class MirrorWriter {
 public:
  // Creates the segment `key` for frames of up to maxBytes of pixels. False with *error.
  bool create(const QString& key, int maxBytes, QString* error);
  bool active() const { return memory_.isAttached(); }
  // Copies the frame in; false when it is larger than the segment.
  bool write(int width, int height, const uchar* rgb, int bytesPerLine, double timeS);
  uint64_t written() const { return seq_; }
  void close();

 private:
  QSharedMemory memory_;
  int capacity_ = 0;
  uint64_t seq_ = 0;
};

// The workstation's side.
class MirrorReader {
 public:
  // Attaches to the segment the session created (read-only). False with *error.
  bool attach(const QString& key, QString* error);
  bool attached() const { return memory_.isAttached(); }
  // The newest frame; false when none was written yet or the header is not a mirror's.
  bool read(MirrorImage* out);
  void detach() { memory_.detach(); }

 private:
  QSharedMemory memory_;
};

// The segment's size for frames of `maxBytes` pixels.
int mirrorSegmentBytes(int maxBytes);

}  // namespace fivrs::session
