#pragma once
// fivrs-session's command line (INTERFACES.md), parsed into one value so the process, the
// workstation's launcher and the tests agree on it.
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "sim/streams/Burr.h"
#include "io/recording/CameraCompression.h"

namespace fivrs::session {

enum class Output { Window, Hmd };

struct SessionOptions {
  QString anatomy;                 // a data source PATH (INTERFACES.md), e.g. demo:temporal-bone
  Output output = Output::Window;
  int screen = -1;                 // index into the screens; -1: the primary one
  QString profilePath;             // headset profile JSON, or a built-in preset name; empty: vive-pro
  QString recordFolder;            // empty: not recorded
  QString participant = QStringLiteral("anonymous");
  QString controlSocket;           // the workstation's QLocalServer name; empty: unsupervised
  QString eyeTracker;              // pupil://HOST:PORT; empty: none
  int frames = 0;                  // > 0: render that many frames, then end
  double durationS = 0.0;          // > 0: run that long (wall clock), then end
  QString screenshot;              // save the last presented frame there at the end
  // Extension: record the extra cameras (stereo pair, segmentation, depth) at this rate into the
  // recording's /vision_data; 0: off. FIVRS recorded at 10 Hz.
  double camerasHz = 0.0;
  // How the camera frames are compressed (io/recording/ChunkCompressor.h): lz4 costs the least
  // CPU, deflate makes files every HDF5 reader decodes without a filter plugin.
  recording::CameraCompression cameraCompression = recording::kDefaultCameraCompression;
  // Extensions beyond INTERFACES.md, used by the workstation's Session dock: the burr sizes the
  // trainee may cycle through, and the burr mounted at the start.
  std::vector<double> burrSizesMm{1.0, 2.0, 4.0, 6.0};
  sim::Burr burr;

  // Whether a burr of this size is in the session's set.
  bool allowsBurrSize(double mm) const;
  // The arguments that reproduce these options (the workstation launches with them).
  QStringList toArguments() const;
};

// Parses argv (without the program name). On error returns nothing and says what is wrong and
// what to do in *error. "--help" returns nothing with *error empty and *help set.
std::optional<SessionOptions> parseSessionOptions(const QStringList& arguments, QString* error, QString* help = nullptr);

}  // namespace fivrs::session
