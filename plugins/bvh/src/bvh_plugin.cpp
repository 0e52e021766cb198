#include "bvh_plugin.h"

#include <string_view>

#include "inkrig/bvh/read_bvh.h"

namespace inkrig::bvh {

QString BvhPlugin::name() const {
    return QStringLiteral("BVH");
}

QStringList BvhPlugin::extensions() const {
    return {QStringLiteral("bvh")};
}

bool BvhPlugin::probe(QByteArrayView head, const QString&) const {
    return looksLikeBvh(std::string_view(head.data(), size_t(head.size())));
}

Result<plugins::MotionImport> BvhPlugin::import(const QString& path) const {
    return readBvhFile(std::filesystem::path(path.toStdString()));
}

}  // namespace inkrig::bvh
