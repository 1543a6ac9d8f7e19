#include "ControlChannel.h"

#include <QLocalSocket>

namespace fivrs::session {

ControlChannel::ControlChannel(QLocalSocket* socket, QObject* parent) : QObject(parent), socket_(socket) {
  socket_->setParent(this);
  connect(socket_, &QLocalSocket::readyRead, this, &ControlChannel::onReadyRead);
  connect(socket_, &QLocalSocket::disconnected, this, &ControlChannel::disconnected);
}

void ControlChannel::send(const QJsonObject& message) {
  if (socket_->state() != QLocalSocket::ConnectedState) return;
  socket_->write(encodeMessage(message));
  socket_->flush();
}

bool ControlChannel::connected() const { return socket_->state() == QLocalSocket::ConnectedState; }

void ControlChannel::close() {
  socket_->flush();
  socket_->disconnectFromServer();
}

void ControlChannel::onReadyRead() {
  decoder_.append(socket_->readAll());
  while (std::optional<QJsonObject> message = decoder_.next()) emit messageReceived(*message);
  if (!decoder_.error().isEmpty()) {
    emit protocolError(decoder_.error());
    socket_->abort();
  }
}

}  // namespace fivrs::session
