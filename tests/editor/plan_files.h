#pragma once

#include <QFile>
#include <QString>
#include <QTemporaryDir>
#include <algorithm>
#include <gtest/gtest.h>
#include <string>

namespace yalta::editor::test {

// A small valid plan, not in canonical form (no blank lines between declarations).
inline const std::string kValidPlan = "(class step (kind atomic) (duration 1 3))\n"
                                      "(action act1 step)\n"
                                      "(plan p (params) (seq (act ActAtom act1)))\n";

// The same plan whose instance names a class that does not exist.
inline const std::string kUnknownClassPlan = "(class step (kind atomic) (duration 1 3))\n"
                                             "(action act1 nosuch)\n"
                                             "(plan p (params) (seq (act ActAtom act1)))\n";

// Plan files in a temporary folder that lives as long as the object.
class PlanFiles {
public:
    QString write(const QString &name, const std::string &text) {
        const QString path = m_dir.filePath(name);
        QFile file(path);
        EXPECT_TRUE(file.open(QIODevice::WriteOnly)) << path.toStdString();
        file.write(text.data(), static_cast<qint64>(text.size()));
        return path;
    }
    QString path(const QString &name) const { return m_dir.filePath(name); }

private:
    QTemporaryDir m_dir;
};

// The 1-based number of the first line of text containing needle, 0 if none does.
inline int lineOf(const std::string &text, const std::string &needle) {
    const std::size_t at = text.find(needle);
    if (at == std::string::npos)
        return 0;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

} // namespace yalta::editor::test
