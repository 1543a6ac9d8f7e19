#include "InputMixer.h"

#include <algorithm>
#include <cmath>

#include "HapticDevice.h"
#include "PoseMath.h"

namespace fivrs::devices {
namespace {

constexpr double kMaxTickS = 0.05;

bool isCommandDevice(uint32_t capabilities) { return (capabilities & (kPedal | kAbsolutePose)) != 0; }

}  // namespace

InputMixer::InputMixer(sim::LatestValue<sim::DrillInput>* output, QObject* parent)
    : QObject(parent), output_(output) {
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, [this] {
    const double dt = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
    clock_.restart();
    tick(dt);
  });
  current_.drillOn = false;
  current_.speed = 0.0;
  publish();
}

void InputMixer::addDevice(InputDevice* device) {
  if (!device || find(device)) return;
  Entry e;
  e.device = device;
  e.key = device;
  e.serial = nextSerial_++;
  e.capabilities = device->capabilities();
  e.kind = device->kind();
  e.name = device->displayName();
  e.connected = false;
  entries_.append(e);
  if (auto* haptic = qobject_cast<HapticDevice*>(device)) haptic->setWorkspaceRotation(tracker_.workspace().rotation);
  connect(device, &InputDevice::connectionChanged, this, [this, device] {
    if (Entry* entry = find(device)) onConnectionChanged(*entry);
  });
  connect(device, &InputDevice::actionRequested, this, &InputMixer::onAction);
  // destroyed() comes from ~QObject: the InputDevice part is gone, so only the cached entry is used.
  connect(device, &QObject::destroyed, this, [this](QObject* gone) {
    Entry* entry = find(gone);
    if (!entry) return;
    if (entry->connected) onDeviceGone(*entry, tr("removed"));
    entries_.removeIf([gone](const Entry& other) { return other.key == gone; });
    publish();
  });
  onConnectionChanged(entries_.last());
  publish();
}

void InputMixer::removeDevice(InputDevice* device) {
  Entry* entry = find(device);
  if (!entry) return;
  if (entry->connected) onDeviceGone(*entry, tr("removed"));
  device->disconnect(this);
  entries_.removeIf([device](const Entry& e) { return e.key == device; });
  publish();
}

QList<InputDevice*> InputMixer::devices() const {
  QList<InputDevice*> out;
  for (const Entry& e : entries_)
    if (e.device) out.append(e.device.data());
  return out;
}

InputMixer::Entry* InputMixer::find(const QObject* device) {
  for (Entry& e : entries_)
    if (e.key == device) return &e;
  return nullptr;
}

void InputMixer::setHapticWorkspace(const HapticWorkspace& workspace, WorkspaceAnchor anchor) {
  tracker_.setWorkspace(workspace);
  anchor_ = anchor;
  if (anchor == WorkspaceAnchor::KeepGoal) tracker_.detachAbsolute();
  for (const Entry& e : entries_)
    if (auto* haptic = qobject_cast<HapticDevice*>(e.device.data())) haptic->setWorkspaceRotation(tracker_.workspace().rotation);
}

void InputMixer::setDefaultSpeed(double speed) {
  if (!std::isfinite(speed)) return;
  defaultSpeed_ = std::clamp(speed, 0.0, 1.0);
  publish();
}

void InputMixer::setPedalThreshold(double threshold) {
  if (!std::isfinite(threshold)) return;
  threshold_ = std::clamp(threshold, 0.0, 0.95);
  publish();
}

void InputMixer::start(int intervalMs) {
  clock_.start();
  timer_.start(std::max(1, intervalMs));
}

void InputMixer::stop() { timer_.stop(); }

void InputMixer::tick(double dtS) {
  const double dt = std::isfinite(dtS) ? std::clamp(dtS, 0.0, kMaxTickS) : 0.0;
  // By index: a poll may report a disconnect, which is handled (and published) right here.
  for (int i = 0; i < entries_.size(); ++i) {
    QPointer<InputDevice> device = entries_[i].device;
    if (!device) continue;
    device->poll();
    if (Entry* e = find(device.data()); e && e->connected) e->polled = true;
  }
  updateGoal(dt);
  publish();
}

void InputMixer::toggleDrill() { onAction(DeviceAction::DrillToggle); }

void InputMixer::onConnectionChanged(Entry& entry) {
  if (!entry.device) return;
  const bool now = entry.device->isConnected();
  if (now && !entry.connected) {
    entry.connected = true;
    entry.polled = false;
    lost_.remove(entry.serial);  // it came back; the drill still waits for the user
    publish();
  } else if (!now && entry.connected) {
    onDeviceGone(entry, entry.device->statusMessage());
  } else {
    updateStatus();
  }
}

void InputMixer::onDeviceGone(Entry& entry, const QString& why) {
  entry.connected = false;
  if (!isCommandDevice(entry.capabilities)) {
    publish();  // its velocities were cleared with its state: the goal just stops
    return;
  }
  toggle_ = false;
  pedalArmed_ = false;
  lost_.insert(entry.serial);
  // A device error (a haptic device's lost communication, warm motors) says what to do itself.
  const bool failed = entry.device && entry.device->connectionState() == ConnectionState::Error;
  if (failed && !why.isEmpty())
    lostMessage_ = tr("%1 '%2' stopped the drill: %3").arg(QString::fromUtf8(deviceKindName(entry.kind)), entry.name, why);
  else
    lostMessage_ = tr("%1 '%2' disconnected%3: drill stopped.")
                       .arg(QString::fromUtf8(deviceKindName(entry.kind)), entry.name,
                            why.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(why));
  publish();
  emit commandDeviceLost(lostMessage_);
}

void InputMixer::onAction(DeviceAction action) {
  switch (action) {
    case DeviceAction::DrillToggle:
      if (pedalAttached()) break;  // the pedal alone commands the drill
      toggle_ = !toggle_;
      if (toggle_) lost_.clear();  // the user turned it on again: the loss is acknowledged
      publish();
      break;
    case DeviceAction::BurrNext: stepBurr(+1); break;
    case DeviceAction::BurrPrevious: stepBurr(-1); break;
    case DeviceAction::BurrTypeToggle:
      burr_.type = burr_.type == sim::BurrType::Cutting ? sim::BurrType::Diamond : sim::BurrType::Cutting;
      emit burrChangeRequested(burr_);
      break;
    case DeviceAction::IrrigationToggle: setIrrigation(!irrigation_); break;
  }
}

void InputMixer::setIrrigation(bool on) {
  if (on == irrigation_) return;
  irrigation_ = on;
  publish();
  emit irrigationChanged(on);
}

void InputMixer::setBurrSizes(std::vector<double> sizesMm) {
  if (!sizesMm.empty()) burrSizes_ = std::move(sizesMm);
}

void InputMixer::stepBurr(int direction) {
  const auto& sizes = burrSizes_;
  const int n = static_cast<int>(sizes.size());
  int nearest = 0;
  for (int i = 1; i < n; ++i)
    if (std::abs(sizes[i] - burr_.diameterMm) < std::abs(sizes[nearest] - burr_.diameterMm)) nearest = i;
  burr_.diameterMm = sizes[static_cast<std::size_t>(((nearest + direction) % n + n) % n)];
  emit burrChangeRequested(burr_);
}

InputMixer::PedalReading InputMixer::readPedals() const {
  PedalReading r;
  for (const Entry& e : entries_) {
    if (!e.device || !e.connected || !(e.capabilities & kPedal)) continue;
    const double v = e.device->input().pedal;
    if (!r.attached || v > r.value) r.name = e.name;
    r.attached = true;
    r.settled = r.settled && e.polled;
    if (const QString why = e.device->notArmedReason(); !why.isEmpty() && r.notArmedWhy.isEmpty()) {
      r.notArmedName = e.name;
      r.notArmedWhy = why;
    }
    if (std::isfinite(v)) r.value = std::max(r.value, std::clamp(v, 0.0, 1.0));
  }
  return r;
}

bool InputMixer::pedalAttached() const { return readPedals().attached; }

InputDevice* InputMixer::hapticDevice() const {
  for (const Entry& e : entries_)
    if (e.device && e.connected && (e.capabilities & kAbsolutePose)) return e.device.data();
  return nullptr;
}

bool InputMixer::hapticAttached() const { return hapticDevice() != nullptr; }

void InputMixer::updateGoal(double dtS) {
  bool clutch = false;
  Vec3 v{0, 0, 0}, w{0, 0, 0}, camV{0, 0, 0}, camW{0, 0, 0};
  double axial = 0.0;
  for (const Entry& e : entries_) {
    if (!e.device) continue;
    axial += e.device->takeAxialStepMm();  // always taken, so steps never pile up
    if (!e.connected) continue;
    const InputState& in = e.device->input();
    clutch = clutch || in.clutch;
    if (!(e.capabilities & kMotion)) continue;
    if (in.motionTarget == MotionTarget::Camera) {
      camV = add(camV, in.translationMmPerS);
      camW = add(camW, in.rotationRadPerS);
    } else {
      v = add(v, in.translationMmPerS);
      w = add(w, in.rotationRadPerS);
    }
  }
  if (InputDevice* haptic = hapticDevice()) {
    const InputState& in = haptic->input();
    // The camera button holds the drill as the clutch does; the stylus then steers the view.
    tracker_.follow(in.pose, clutch || in.camera);
    if (in.camera) addStylusCameraMotion(in.pose, dtS, &camV, &camW);
    else cameraStylus_.reset();
    hadHaptic_ = true;
  } else {
    if (hadHaptic_) tracker_.detachAbsolute();
    hadHaptic_ = false;
    cameraStylus_.reset();
    if (!clutch) tracker_.integrate(v, w, axial, dtS);
  }
  if (norm(camV) > 0 || norm(camW) > 0) emit cameraMotion(camV, camW, dtS);
}

void InputMixer::addStylusCameraMotion(const Pose& devicePose, double dtS, Vec3* v, Vec3* w) {
  // The stylus' motion since the last tick, mapped into the patient like the drill would be, then
  // into the motion frame: velocities as the SpaceMouse's camera mode gives them.
  const Pose now = tracker_.workspace().toPatient(devicePose);
  if (cameraStylus_ && dtS > 0) {
    const Quat toMotion = quatConjugate(tracker_.motionFrame());
    const Vec3 dp = sub(now.position, cameraStylus_->position);
    const Vec3 dr = quatToRotationVector(quatMultiply(now.rotation, quatConjugate(cameraStylus_->rotation)));
    *v = add(*v, scale(sim::rotate(toMotion, dp), 1.0 / dtS));
    *w = add(*w, scale(sim::rotate(toMotion, dr), 1.0 / dtS));
  }
  cameraStylus_ = now;
}

void InputMixer::publish() {
  const PedalReading pedal = readPedals();
  if (pedal.attached && !hadPedal_) {
    // Control passes to the pedal: whatever the toggle said no longer counts, and a pedal that
    // arrives already pressed must be released first.
    toggle_ = false;
    pedalArmed_ = false;
  }
  hadPedal_ = pedal.attached;

  sim::DrillInput in;
  in.goal = tracker_.goal();
  for (const Entry& e : entries_)
    if (e.device && e.connected && e.device->input().clutch) in.clutch = true;
  if (pedal.attached) {
    const bool pressed = pedal.value > threshold_;
    // Only a real reading arms the pedal: until a reconnected pedal has been read, its
    // "released" is a default, and the foot may still be down.
    if (!pressed && pedal.settled) pedalArmed_ = true;
    in.drillOn = pressed && pedalArmed_;
    if (in.drillOn) lost_.clear();  // pressing the pedal is turning the drill on again
    in.speed = in.drillOn ? pedal.value : 0.0;
  } else {
    in.drillOn = toggle_;
    in.speed = toggle_ ? defaultSpeed_ : 0.0;
  }
  in.commandDeviceConnected = lost_.isEmpty();
  in.irrigation = irrigation_;
  if (output_) output_->write(in);
  const bool drillChanged = in.drillOn != current_.drillOn;
  current_ = in;
  if (drillChanged) emit drillOnChanged(in.drillOn);
  updateStatus();
}

void InputMixer::updateStatus() {
  const PedalReading pedal = readPedals();
  QString s;
  if (!lost_.isEmpty()) {
    s = lostMessage_ + QLatin1Char(' ') +
        (pedal.attached ? tr("Release and press the foot pedal to drill again.")
                        : tr("Use the drill toggle (Space) to drill again."));
  } else if (pedal.attached) {
    if (current_.drillOn)
      s = tr("Drill on (foot pedal '%1').").arg(pedal.name);
    else if (!pedal.notArmedWhy.isEmpty())
      s = tr("Foot pedal '%1' is not armed: %2.").arg(pedal.notArmedName, pedal.notArmedWhy);
    else if (pedalArmed_)
      s = tr("Foot pedal '%1' controls the drill.").arg(pedal.name);
    else
      s = tr("Release the foot pedal '%1' to arm it.").arg(pedal.name);
  } else {
    s = current_.drillOn ? tr("No foot pedal: drill on (Space turns it off).")
                         : tr("No foot pedal: drill off (Space turns it on).");
  }
  if (s == status_) return;
  status_ = s;
  emit statusMessageChanged(status_);
}

}  // namespace fivrs::devices
