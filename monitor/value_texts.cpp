#include "monitor/value_texts.h"

namespace yalta::monitor {

namespace {

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

} // namespace

QString exactValueText(const expr::Value &value) {
    struct Text {
        QString operator()(std::monostate) const { return QStringLiteral("null"); }
        QString operator()(bool b) const {
            return b ? QStringLiteral("true") : QStringLiteral("false");
        }
        QString operator()(double d) const { return qs(expr::numberText(d)); }
        QString operator()(const std::string &s) const {
            return QLatin1Char('"') + qs(s) + QLatin1Char('"');
        }
        QString operator()(const expr::Vec3 &v) const {
            return QStringLiteral("(vec %1 %2 %3)")
                .arg(qs(expr::numberText(v.x)), qs(expr::numberText(v.y)),
                     qs(expr::numberText(v.z)));
        }
    };
    return std::visit(Text{}, value);
}

QString readableNumberText(double number) {
    return QString::number(number, 'g', 6);
}

QString readableValueText(const expr::Value &value) {
    if (const double *d = std::get_if<double>(&value))
        return readableNumberText(*d);
    if (const expr::Vec3 *v = std::get_if<expr::Vec3>(&value))
        return QStringLiteral("(vec %1 %2 %3)")
            .arg(readableNumberText(v->x), readableNumberText(v->y), readableNumberText(v->z));
    return exactValueText(value);
}

} // namespace yalta::monitor
