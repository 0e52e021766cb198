#pragma once

#include <QString>
#include <QtGlobal>

#include "inkrig/base/version.h"

// What both programs say about their version (`inkrig --version`, the studio's About box).
namespace inkrig {

/// "Qt 6.4.2, CGAL 5.5.1, Eigen 3.4.0, Clipper 6.4.2": the libraries both programs are built
/// with (Qt's running version follows in brackets when it differs from the one built against).
inline QString coreLibraryVersions() {
    QString qt = QStringLiteral("Qt %1").arg(QString::fromLatin1(kQtBuildVersion));
    if (QString::fromLatin1(qVersion()) != QString::fromLatin1(kQtBuildVersion))
        qt += QStringLiteral(" (running %1)").arg(QString::fromLatin1(qVersion()));
    return QStringLiteral("%1, CGAL %2, Eigen %3, Clipper %4")
        .arg(qt, QString::fromLatin1(kCgalBuildVersion), QString::fromLatin1(kEigenBuildVersion),
             QString::fromLatin1(kClipperBuildVersion));
}

}  // namespace inkrig
