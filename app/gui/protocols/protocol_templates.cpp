#include "gui/protocols/protocol_templates.hpp"

#include <QFile>
#include <QFileInfo>

#include "gui/shell/demo_clinic.hpp"

#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/protocol_file.hpp"

namespace ulel::app {

std::vector<ProtocolTemplate> protocolTemplates() {
  std::vector<ProtocolTemplate> out;
  for (const QString& path : exampleProtocolResources()) {  // the embedded protocols/examples
    const QString name = QFileInfo(path).fileName();
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) continue;
    try {
      out.push_back({name, protocols::parseProtocol(f.readAll().toStdString())});
    } catch (const protocols::ProtocolError&) {
      continue;
    }
  }
  return out;
}

}  // namespace ulel::app
