#pragma once
// One end of the supervision connection: a QLocalSocket speaking ControlProtocol messages.
#include <QJsonObject>
#include <QObject>

#include "ControlProtocol.h"

class QLocalSocket;

namespace fivrs::session {

class ControlChannel : public QObject {
  Q_OBJECT
 public:
  // Takes ownership of the socket (connected or connecting).
  explicit ControlChannel(QLocalSocket* socket, QObject* parent = nullptr);

  void send(const QJsonObject& message);
  bool connected() const;
  void close();
  QLocalSocket* socket() const { return socket_; }

 signals:
  void messageReceived(const QJsonObject& message);
  // The peer sent something that is not the protocol; the channel closes.
  void protocolError(const QString& message);
  void disconnected();

 private:
  void onReadyRead();

  QLocalSocket* socket_;
  MessageDecoder decoder_;
};

}  // namespace fivrs::session
