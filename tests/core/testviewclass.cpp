#include <QTest>

#include "detection/viewclass.h"

using namespace tandem;

class TestViewClass : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void rolesFromNames_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("role");
        QTest::newRow("all") << QStringLiteral("wifi_all") << int(CascadeRole::All);
        QTest::newRow("paper spelling")
            << QStringLiteral("Wifi_Front_Back") << int(CascadeRole::FrontBack);
        QTest::newRow("side") << QStringLiteral("wifi_side") << int(CascadeRole::Side);
        QTest::newRow("fb extreme")
            << QStringLiteral("wifi_fb_extreme") << int(CascadeRole::FrontBackExtreme);
        QTest::newRow("side extreme is not side")
            << QStringLiteral("wifi_side_extreme") << int(CascadeRole::SideExtreme);
        QTest::newRow("dashes") << QStringLiteral("my-bot-side-extreme")
                                << int(CascadeRole::SideExtreme);
        QTest::newRow("stock") << QStringLiteral("haarcascade_fullbody") << int(CascadeRole::Other);
        QTest::newRow("suffix inside a word")
            << QStringLiteral("seaside") << int(CascadeRole::Other);
    }
    void rolesFromNames()
    {
        QFETCH(QString, name);
        QFETCH(int, role);
        QCOMPARE(int(cascadeRoleFromName(name)), role);
    }

    void orientedRolesGiveClasses()
    {
        QVERIFY(!isOriented(CascadeRole::All));
        QVERIFY(!isOriented(CascadeRole::Other));
        QVERIFY(isOriented(CascadeRole::Side));
        QCOMPARE(viewClassOf(CascadeRole::FrontBackExtreme), ViewClass::FrontBackExtreme);
        QCOMPARE(viewClassName(ViewClass::SideExtreme), QStringLiteral("side_extreme"));
        QCOMPARE(viewClassName(ViewClass::Unknown), QStringLiteral("unknown"));
    }
};

QTEST_APPLESS_MAIN(TestViewClass)
#include "testviewclass.moc"
