<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>ms::DatabaseBrowser</name>
    <message numerus="yes">
        <source>%n clip(s)</source>
        <translation>
            <numerusform>%n clip</numerusform>
            <numerusform>%n clips</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n clip(s)</source>
        <translation>
            <numerusform>%1 of %n clip</numerusform>
            <numerusform>%1 of %n clips</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ms::MainWindow</name>
    <message numerus="yes">
        <source>Composed %1 (%n frames); File ▸ Export Motion writes it</source>
        <translation>
            <numerusform>Composed %1 (%n frame); File ▸ Export Motion writes it</numerusform>
            <numerusform>Composed %1 (%n frames); File ▸ Export Motion writes it</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ms::SegmentsModel</name>
    <message numerus="yes">
        <source>%n matching clip(s)</source>
        <translation>
            <numerusform>%n matching clip</numerusform>
            <numerusform>%n matching clips</numerusform>
        </translation>
    </message>
</context>
</TS>