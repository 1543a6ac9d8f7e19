#include "ControlProtocol.h"

#include <QJsonDocument>
#include <QJsonParseError>

namespace fivrs::session {

QByteArray encodeMessage(const QJsonObject& message) {
  QByteArray line = QJsonDocument(message).toJson(QJsonDocument::Compact);
  line.append('\n');
  return line;
}

std::optional<QJsonObject> MessageDecoder::next() {
  if (!error_.isEmpty()) return std::nullopt;
  const qsizetype end = buffer_.indexOf('\n');
  if (end < 0) {
    if (buffer_.size() > kMaxLineBytes) error_ = QStringLiteral("a message longer than 1 MB: the peer does not speak the FIVRS session protocol");
    return std::nullopt;
  }
  const QByteArray line = buffer_.left(end);
  buffer_.remove(0, end + 1);
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(line, &parse);
  if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
    error_ = QStringLiteral("not a JSON object (%1): '%2'").arg(parse.errorString(), QString::fromUtf8(line.left(80)));
    return std::nullopt;
  }
  const QJsonObject message = doc.object();
  if (!message.value("type").isString()) {
    error_ = QStringLiteral("a message without a \"type\": '%1'").arg(QString::fromUtf8(line.left(80)));
    return std::nullopt;
  }
  return message;
}

QJsonObject helloMessage(qint64 pid, const QString& softwareVersion) {
  return {{"type", "hello"}, {"protocol", kProtocolVersion}, {"pid", pid}, {"software_version", softwareVersion}};
}

QJsonObject welcomeMessage() { return {{"type", "welcome"}, {"protocol", kProtocolVersion}}; }

QJsonObject errorMessage(const QString& text) { return {{"type", "error"}, {"message", text}}; }

QJsonObject commandMessage(int id, const QString& command, QJsonObject arguments) {
  arguments.insert("type", "command");
  arguments.insert("id", id);
  arguments.insert("command", command);
  return arguments;
}

QJsonObject replyMessage(int id, bool ok, const QString& text) {
  return {{"type", "reply"}, {"id", id}, {"ok", ok}, {"message", text}};
}

QJsonObject logMessage(const QString& text) { return {{"type", "log"}, {"text", text}}; }

}  // namespace fivrs::session
