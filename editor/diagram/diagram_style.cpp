#include "editor/diagram/diagram_style.h"

#include <QFile>
#include <QPainter>
#include <QSvgRenderer>

namespace yalta::editor::diagram {

namespace {

QFont makeFont(double pointSize, bool bold, bool italic) {
    QFont font(QStringLiteral("Sans Serif"));
    font.setStyleHint(QFont::SansSerif);
    font.setPointSizeF(pointSize);
    font.setBold(bold);
    font.setItalic(italic);
    return font;
}

} // namespace

DiagramStyle::DiagramStyle()
    : m_title(makeFont(9.5, true, false))
    , m_subtitle(makeFont(8.5, false, false))
    , m_caption(makeFont(8, false, true))
    , m_titleMetrics(m_title)
    , m_subtitleMetrics(m_subtitle)
    , m_captionMetrics(m_caption) {
    const QFontMetricsF *metrics[3] = {&m_titleMetrics, &m_subtitleMetrics, &m_captionMetrics};
    for (std::size_t role = 0; role < 3; ++role)
        for (int c = 32; c < 127; ++c)
            m_asciiAdvance[role][static_cast<std::size_t>(c)] =
                metrics[role]->horizontalAdvance(QLatin1Char(static_cast<char>(c)));
}

const QFont &DiagramStyle::font(TextRole role) const {
    switch (role) {
    case TextRole::Title:
        return m_title;
    case TextRole::Subtitle:
        return m_subtitle;
    case TextRole::Caption:
        return m_caption;
    }
    return m_subtitle;
}

double DiagramStyle::width(std::string_view text, TextRole role) const {
    // Kerning makes a shaped text at most a little narrower than the sum of its advances,
    // so the sum is a safe width for a box.
    const auto &advance = m_asciiAdvance[static_cast<std::size_t>(role)];
    double sum = 0;
    bool ascii = true;
    for (const char c : text) {
        const auto code = static_cast<unsigned char>(c);
        if (code < 32 || code >= 127) {
            ascii = false;
            break;
        }
        sum += advance[code];
    }
    if (ascii)
        return sum;
    const QString string = QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
    switch (role) {
    case TextRole::Title:
        return m_titleMetrics.horizontalAdvance(string);
    case TextRole::Subtitle:
        return m_subtitleMetrics.horizontalAdvance(string);
    case TextRole::Caption:
        return m_captionMetrics.horizontalAdvance(string);
    }
    return 0;
}

QPixmap DiagramStyle::icon(const std::string &name, int size) const {
    const QString key = QString::fromStdString(name) + QLatin1Char('@') + QString::number(size);
    const auto cached = m_icons.constFind(key);
    if (cached != m_icons.constEnd())
        return *cached;
    QPixmap pixmap;
    QSvgRenderer renderer(
        QStringLiteral(":/icons/diagram/%1.svg").arg(QString::fromStdString(name)));
    if (renderer.isValid()) {
        pixmap = QPixmap(size, size);
        pixmap.fill(Qt::transparent);
        QPainter painter(&pixmap);
        renderer.render(&painter);
    }
    m_icons.insert(key, pixmap);
    return pixmap;
}

// On dark, the statuses keep their hues (green runs, red is trapped, amber waits) as
// deep fills under light ink, with bright borders, so that they read as on paper.
QColor DiagramStyle::fill(std::optional<exec::NodeStatus> status) const {
    if (!status)
        return m_dark ? QColor(0x2b, 0x2d, 0x30) : QColor(0xff, 0xff, 0xff);
    switch (*status) {
    case exec::NodeStatus::Pending:
        return m_dark ? QColor(0x30, 0x33, 0x38) : QColor(0xf6, 0xf8, 0xfa);
    case exec::NodeStatus::Delayed:
        return m_dark ? QColor(0x45, 0x3c, 0x1e) : QColor(0xff, 0xf5, 0xd6);
    case exec::NodeStatus::Checking:
        return m_dark ? QColor(0x5a, 0x4a, 0x12) : QColor(0xff, 0xea, 0x9e);
    case exec::NodeStatus::Armed:
        return m_dark ? QColor(0x5c, 0x3f, 0x1a) : QColor(0xff, 0xdd, 0xb0);
    case exec::NodeStatus::Running:
        return m_dark ? QColor(0x1d, 0x4d, 0x2b) : QColor(0xc9, 0xf0, 0xd0);
    case exec::NodeStatus::Trapped:
        return m_dark ? QColor(0x5e, 0x1f, 0x22) : QColor(0xff, 0xc9, 0xc9);
    case exec::NodeStatus::Done:
        return m_dark ? QColor(0x2a, 0x3a, 0x2e) : QColor(0xdc, 0xe6, 0xdc);
    case exec::NodeStatus::Skipped:
        return m_dark ? QColor(0x36, 0x36, 0x36) : QColor(0xec, 0xec, 0xec);
    }
    return fill(std::nullopt);
}

QColor DiagramStyle::border(std::optional<exec::NodeStatus> status) const {
    if (!status)
        return ink();
    switch (*status) {
    case exec::NodeStatus::Running:
        return m_dark ? QColor(0x4c, 0xc3, 0x6a) : QColor(0x1a, 0x7f, 0x37);
    case exec::NodeStatus::Trapped:
        return m_dark ? QColor(0xff, 0x6b, 0x6b) : QColor(0xcf, 0x22, 0x2e);
    case exec::NodeStatus::Checking:
    case exec::NodeStatus::Armed:
    case exec::NodeStatus::Delayed:
        return m_dark ? QColor(0xe8, 0xb3, 0x30) : QColor(0xbf, 0x87, 0x00);
    case exec::NodeStatus::Skipped:
        return m_dark ? QColor(0x80, 0x80, 0x80) : QColor(0xaa, 0xaa, 0xaa);
    default:
        return ink();
    }
}

} // namespace yalta::editor::diagram
