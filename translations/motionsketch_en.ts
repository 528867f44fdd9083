<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>MotionGraph</name>
    <message numerus="yes">
        <source>the walk goes on %n more cycle(s) (%1 s) to reach the route&apos;s end: what follows it plays that much later</source>
        <translation>
            <numerusform>the walk goes on %n more cycle (%1 s) to reach the route&apos;s end: what follows it plays that much later</numerusform>
            <numerusform>the walk goes on %n more cycles (%1 s) to reach the route&apos;s end: what follows it plays that much later</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>NodeItem</name>
    <message numerus="yes">
        <source>%n keyframe(s) on the sketch&apos;s times</source>
        <translation>
            <numerusform>%n keyframe on the sketch&apos;s time</numerusform>
            <numerusform>%n keyframes on the sketch&apos;s times</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n keyframe(s) pinned</source>
        <translation>
            <numerusform>%n keyframe pinned</numerusform>
            <numerusform>%n keyframes pinned</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>SegmentChoiceModel</name>
    <message numerus="yes">
        <source>%1 · %n clip(s), best %2</source>
        <translation>
            <numerusform>%1 · %n clip, best %2</numerusform>
            <numerusform>%1 · %n clips, best %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 · %n clip(s)</source>
        <translation>
            <numerusform>%1 · %n clip</numerusform>
            <numerusform>%1 · %n clips</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>TimeWarp</name>
    <message numerus="yes">
        <source>keyframe %1 plays %n frame(s) late</source>
        <translation>
            <numerusform>keyframe %1 plays %n frame late</numerusform>
            <numerusform>keyframe %1 plays %n frames late</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>keyframe %1 plays %n frame(s) early</source>
        <translation>
            <numerusform>keyframe %1 plays %n frame early</numerusform>
            <numerusform>keyframe %1 plays %n frames early</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ms::CompositionController</name>
    <message numerus="yes">
        <source>Composed %1 (%n frames); Edit ▸ Undo brings back the graph before</source>
        <translation>
            <numerusform>Composed %1 (%n frame); Edit ▸ Undo brings back the graph before</numerusform>
            <numerusform>Composed %1 (%n frames); Edit ▸ Undo brings back the graph before</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1. %n note(s): %2</source>
        <translation>
            <numerusform>%1. Note: %2</numerusform>
            <numerusform>%1. %n notes: %2</numerusform>
        </translation>
    </message>
</context>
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
    <name>ms::DatabaseController</name>
    <message numerus="yes">
        <source>%L1 of %Ln clip(s) labelled</source>
        <translation>
            <numerusform>%L1 of %Ln clip labelled</numerusform>
            <numerusform>%L1 of %Ln clips labelled</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ms::NodeInspector</name>
    <message numerus="yes">
        <source>%n drawn pose(s), from the sketch</source>
        <translation>
            <numerusform>%n drawn pose, from the sketch</numerusform>
            <numerusform>%n drawn poses, from the sketch</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n point(s), %1 m long, from the sketch&apos;s floor plan</source>
        <translation>
            <numerusform>%n point, %1 m long, from the sketch&apos;s floor plan</numerusform>
            <numerusform>%n points, %1 m long, from the sketch&apos;s floor plan</numerusform>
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
<context>
    <name>ms::SettingsDialog</name>
    <message numerus="yes">
        <source>%L1 of %Ln file(s) get a label</source>
        <translation>
            <numerusform>%L1 of %Ln file gets a label</numerusform>
            <numerusform>%L1 of %Ln files get a label</numerusform>
        </translation>
    </message>
</context>
</TS>
