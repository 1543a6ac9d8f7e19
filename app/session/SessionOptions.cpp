#include "SessionOptions.h"

#include <QCommandLineParser>
#include <cmath>

namespace fivrs::session {

namespace {

struct Parser {
  QCommandLineParser cli;
  QCommandLineOption anatomy{"anatomy", "Data source to drill (a file, folder or demo:temporal-bone).", "PATH"};
  QCommandLineOption output{"output", "window (a desktop window) or hmd (side-by-side, lens-corrected).", "MODE", "window"};
  QCommandLineOption screen{"screen", "Screen index for the output (default: the primary screen).", "N"};
  QCommandLineOption profile{"profile", "Headset profile JSON, or a built-in preset name (vive-pro).", "HEADSET.json"};
  QCommandLineOption record{"record", "Record the session (HDF5) into this folder.", "DIR"};
  QCommandLineOption participant{"participant", "Participant pseudonym written into the recording.", "ID", "anonymous"};
  QCommandLineOption control{"control", "Local socket of the supervising workstation.", "SOCKET"};
  QCommandLineOption eyeTracker{"eye-tracker", "Pupil Capture's network API, pupil://HOST:PORT.", "URL"};
  QCommandLineOption frames{"frames", "Render N frames, then end.", "N"};
  QCommandLineOption duration{"duration", "Run this many seconds (wall clock), then end.", "SECONDS"};
  QCommandLineOption screenshot{"screenshot", "Save the last presented frame to FILE.png.", "FILE.png"};
  QCommandLineOption burrs{"burrs", "Burr sizes (mm) the trainee may use, e.g. 2,4,6.", "LIST", "1,2,4,6"};
  QCommandLineOption burr{"burr", "Burr mounted at the start, e.g. 4 or 4:diamond.", "MM[:TYPE]", "4:cutting"};
  QCommandLineOption cameras{"cameras", "Record the stereo, segmentation and depth cameras at HZ (0: off).", "HZ", "0"};
  QCommandLineOption cameraCompression{
      "camera-compression",
      "How camera frames are compressed: lz4 (least CPU; readers need HDF5's LZ4 filter), deflate (any HDF5 reader) "
      "or none.",
      "CODEC", QString::fromStdString(recording::compressionName(recording::kDefaultCameraCompression))};

  Parser() {
    cli.setApplicationDescription("FIVRS immersive drilling session (normally launched by the workstation).");
    cli.addHelpOption();
    cli.addVersionOption();
    for (const QCommandLineOption* o : {&anatomy, &output, &screen, &profile, &record, &participant, &control,
                                        &eyeTracker, &frames, &duration, &screenshot, &burrs, &burr, &cameras, &cameraCompression})
      cli.addOption(*o);
  }
};

std::optional<sim::Burr> parseBurr(const QString& text) {
  const QStringList parts = text.split(':');
  bool ok = false;
  sim::Burr b;
  b.diameterMm = parts.value(0).toDouble(&ok);
  if (!ok || parts.size() > 2) return std::nullopt;
  if (parts.size() == 2) {
    const auto type = sim::parseBurrType(parts[1].toStdString());
    if (!type) return std::nullopt;
    b.type = *type;
  }
  return b;
}

bool isStandardSize(double mm) {
  for (double s : sim::kBurrDiametersMm)
    if (std::abs(s - mm) < 1e-9) return true;
  return false;
}

}  // namespace

bool SessionOptions::allowsBurrSize(double mm) const {
  for (double s : burrSizesMm)
    if (std::abs(s - mm) < 1e-9) return true;
  return false;
}

QStringList SessionOptions::toArguments() const {
  QStringList a{"--anatomy", anatomy, "--output", output == Output::Hmd ? "hmd" : "window"};
  if (screen >= 0) a << "--screen" << QString::number(screen);
  if (!profilePath.isEmpty()) a << "--profile" << profilePath;
  if (!recordFolder.isEmpty()) a << "--record" << recordFolder;
  a << "--participant" << participant;
  if (!controlSocket.isEmpty()) a << "--control" << controlSocket;
  if (!eyeTracker.isEmpty()) a << "--eye-tracker" << eyeTracker;
  if (frames > 0) a << "--frames" << QString::number(frames);
  if (durationS > 0) a << "--duration" << QString::number(durationS);
  if (!screenshot.isEmpty()) a << "--screenshot" << screenshot;
  if (camerasHz > 0)
    a << "--cameras" << QString::number(camerasHz) << "--camera-compression"
      << QString::fromStdString(recording::compressionName(cameraCompression));
  QStringList sizes;
  for (double s : burrSizesMm) sizes << QString::number(s);
  a << "--burrs" << sizes.join(',');
  a << "--burr" << QString::number(burr.diameterMm) + ":" + sim::burrTypeName(burr.type);
  return a;
}

std::optional<SessionOptions> parseSessionOptions(const QStringList& arguments, QString* error, QString* help) {
  Parser p;
  auto fail = [&](const QString& message) -> std::optional<SessionOptions> {
    if (error) *error = message + "; see fivrs-session --help";
    return std::nullopt;
  };
  if (!p.cli.parse(QStringList{"fivrs-session"} + arguments)) return fail(p.cli.errorText());
  if (p.cli.isSet("help") || p.cli.isSet("version")) {
    if (error) error->clear();
    if (help) *help = p.cli.helpText();
    return std::nullopt;
  }
  if (!p.cli.positionalArguments().isEmpty())
    return fail(QString("unexpected argument '%1'").arg(p.cli.positionalArguments().first()));
  SessionOptions o;
  o.anatomy = p.cli.value(p.anatomy);
  if (o.anatomy.isEmpty()) return fail("--anatomy PATH is required (a scan, a .seg.nrrd or demo:temporal-bone)");
  const QString output = p.cli.value(p.output);
  if (output == "window") o.output = Output::Window;
  else if (output == "hmd") o.output = Output::Hmd;
  else return fail(QString("--output must be window or hmd, not '%1'").arg(output));
  bool ok = true;
  if (p.cli.isSet(p.screen)) {
    o.screen = p.cli.value(p.screen).toInt(&ok);
    if (!ok || o.screen < 0) return fail(QString("--screen needs a screen index 0, 1..., not '%1'").arg(p.cli.value(p.screen)));
  }
  o.profilePath = p.cli.value(p.profile);
  o.recordFolder = p.cli.value(p.record);
  o.participant = p.cli.value(p.participant).trimmed();
  if (o.participant.isEmpty()) o.participant = "anonymous";
  o.controlSocket = p.cli.value(p.control);
  o.eyeTracker = p.cli.value(p.eyeTracker);
  if (!o.eyeTracker.isEmpty() && !o.eyeTracker.contains("://"))
    return fail(QString("--eye-tracker needs a URL like pupil://127.0.0.1:50020, not '%1'").arg(o.eyeTracker));
  if (p.cli.isSet(p.frames) && p.cli.isSet(p.duration)) return fail("give --frames or --duration, not both");
  if (p.cli.isSet(p.frames)) {
    o.frames = p.cli.value(p.frames).toInt(&ok);
    if (!ok || o.frames <= 0) return fail(QString("--frames needs a positive count, not '%1'").arg(p.cli.value(p.frames)));
  }
  if (p.cli.isSet(p.duration)) {
    o.durationS = p.cli.value(p.duration).toDouble(&ok);
    if (!ok || !(o.durationS > 0)) return fail(QString("--duration needs positive seconds, not '%1'").arg(p.cli.value(p.duration)));
  }
  o.screenshot = p.cli.value(p.screenshot);
  o.camerasHz = p.cli.value(p.cameras).toDouble(&ok);
  if (!ok || o.camerasHz < 0 || o.camerasHz > 60)
    return fail(QString("--cameras needs a rate from 0 (off) to 60 Hz, not '%1'").arg(p.cli.value(p.cameras)));
  if (o.camerasHz > 0 && o.recordFolder.isEmpty()) return fail("--cameras records into the recording: give --record DIR too");
  if (!recording::parseCompression(p.cli.value(p.cameraCompression).toStdString(), &o.cameraCompression))
    return fail(QString("--camera-compression takes lz4, deflate or none, not '%1'").arg(p.cli.value(p.cameraCompression)));
  o.burrSizesMm.clear();
  for (const QString& s : p.cli.value(p.burrs).split(',', Qt::SkipEmptyParts)) {
    const double mm = s.trimmed().toDouble(&ok);
    if (!ok || !isStandardSize(mm)) return fail(QString("--burrs takes sizes from 1, 2, 4, 6 mm, not '%1'").arg(s));
    o.burrSizesMm.push_back(mm);
  }
  if (o.burrSizesMm.empty()) return fail("--burrs needs at least one size");
  const std::optional<sim::Burr> burr = parseBurr(p.cli.value(p.burr));
  if (!burr || !isStandardSize(burr->diameterMm))
    return fail(QString("--burr needs MM[:cutting|diamond] with MM one of 1, 2, 4, 6, not '%1'").arg(p.cli.value(p.burr)));
  o.burr = *burr;
  if (!o.allowsBurrSize(o.burr.diameterMm)) return fail(QString("the starting burr (%1 mm) is not in --burrs").arg(o.burr.diameterMm));
  return o;
}

}  // namespace fivrs::session
