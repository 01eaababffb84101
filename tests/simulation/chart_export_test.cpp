// Export of the simulation chart (gui.md §4): SVG through Qt Svg, PNG.

#include "simulation_fixture.h"

#include <QFile>
#include <QImage>
#include <QXmlStreamReader>
#include <map>
#include <set>

namespace yalta::simulation::test {

TEST_F(SimulationFixture, exportedSvgParsesAndHasOneRowPerActionAndFact) {
    openFile(planPath("connecteurs.yalta"));
    simulate(false);
    const QString path = m_files.path(QStringLiteral("chart.svg"));
    QString error;
    ASSERT_TRUE(dock()->exportTo(path, &error)) << error.toStdString();

    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    std::map<QString, int> texts; // each <text>'s content, how many times
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == u"text")
            ++texts[xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed()];
    }
    ASSERT_FALSE(xml.hasError()) << xml.errorString().toStdString();

    std::set<std::string> actions;
    for (const sim::ActionInterval &a : chart()->result().actions)
        actions.insert(a.name);
    std::size_t actionRows = 0;
    std::size_t factRows = 0;
    for (const sim::ChartRow &row : chart()->rows()) {
        if (row.kind == sim::ChartRow::Kind::Group)
            continue;
        (row.kind == sim::ChartRow::Kind::Action ? actionRows : factRows)++;
        EXPECT_EQ(texts[QString::fromStdString(row.label)], 1) << row.label;
    }
    EXPECT_EQ(actionRows, actions.size());
    EXPECT_EQ(factRows, chart()->result().facts.size());
    EXPECT_GT(factRows, 0u);
}

TEST_F(SimulationFixture, exportedPngIsTheChartsImage) {
    openFile(planPath("connecteurs.yalta"));
    simulate(false);
    const QString path = m_files.path(QStringLiteral("chart.png"));
    ASSERT_TRUE(dock()->exportTo(path));
    QImage image(path);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), chart()->sceneRect().size().toSize());
}

TEST_F(SimulationFixture, exportToAFolderThatDoesNotExistSaysWhy) {
    openFile(planPath("connecteurs.yalta"));
    simulate(false);
    QString error;
    EXPECT_FALSE(dock()->exportTo(m_files.path(QStringLiteral("no/such/chart.svg")), &error));
    EXPECT_FALSE(error.isEmpty());
}

} // namespace yalta::simulation::test
