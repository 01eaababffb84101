#pragma once

#include "lang/analysis.h"

#include <QDir>
#include <QFile>
#include <QStringList>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace yalta::editor::test {

// The example plans of plans/, by absolute path, in name order.
inline QStringList examplePlans() {
    const QDir dir(QStringLiteral(YALTA_SOURCE_DIR "/plans"));
    QStringList paths;
    for (const QString &name : dir.entryList({QStringLiteral("*.yalta")}, QDir::Files, QDir::Name))
        paths << dir.filePath(name);
    return paths;
}

inline std::string readPlanText(const QString &path) {
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    return file.readAll().toStdString();
}

// The program of a plan file, which must have no error.
inline lang::Program loadExample(const QString &path) {
    lang::Analysis analysis = lang::analyze(readPlanText(path));
    EXPECT_TRUE(analysis.syntaxOk) << path.toStdString();
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << path.toStdString();
    return std::move(analysis.program);
}

// A plan text without its comment lines, as someone who types no comment writes it.
inline std::string withoutCommentLines(const std::string &text) {
    std::istringstream in(text);
    std::string line, bare;
    while (std::getline(in, line)) {
        const std::size_t first = line.find_first_not_of(' ');
        if (first == std::string::npos || line[first] != ';')
            bare += line + '\n';
    }
    return bare;
}

} // namespace yalta::editor::test
