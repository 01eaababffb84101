#pragma once

// What the benchmarks that drive Qt widgets share: a generated plan written to a file,
// and a main() that makes the QApplication (offscreen unless told otherwise) around the
// benchmarks.

#include "util/allocator_policy.h"

#include <QApplication>
#include <QFile>
#include <QString>
#include <QTemporaryDir>
#include <benchmark/benchmark.h>
#include <functional>
#include <string>

namespace yalta::bench {

// The plan text written as dir/name; an empty path when the file cannot be written.
inline QString
writePlanFile(const QTemporaryDir &dir, const QString &name, const std::string &text) {
    const QString path = dir.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return {};
    file.write(text.data(), static_cast<qint64>(text.size()));
    return path;
}

// Runs the benchmarks; beforeQuit frees what must go before the QApplication (windows).
inline int runQtBenchmarks(int argc, char **argv, const std::function<void()> &beforeQuit = {}) {
    yalta::keepFreedMemoryForReuse(); // as the studio does
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    if (beforeQuit)
        beforeQuit();
    return 0;
}

} // namespace yalta::bench
