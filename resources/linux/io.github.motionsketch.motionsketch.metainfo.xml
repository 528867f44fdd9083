<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show. Checked by scripts/package.sh
     (appstreamcli validate, offline). The URLs are the project's placeholder home, the same as
     MOTIONSKETCH_HOMEPAGE in packaging/Packaging.cmake. -->
<component type="desktop-application">
  <id>io.github.motionsketch.motionsketch</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>MotionSketch</name>
  <summary>Find and combine motion-capture clips by sketching stick figures</summary>
  <summary xml:lang="ja">棒人間のスケッチでモーションキャプチャ動作を検索・合成</summary>
  <developer_name>The MotionSketch developers</developer_name>
  <description>
    <p>
      MotionSketch is a tool for animators. Draw a few stick-figure keyframes, in any order and
      from any view, and it finds the clips in a large motion-capture library whose poses and
      timing match the sketch. The matches are shown as Motion Belts: each clip's key poses
      along its timeline, with the part that matched highlighted.
    </p>
    <p>Features:</p>
    <ul>
      <li>Sketch recognition: strokes in any order, heads drawn or left out, limbs in one stroke or several</li>
      <li>3D pose estimation of the drawing, so the search does not depend on the view</li>
      <li>Search by sketch or by example poses, with the timing of the keyframes taken into account</li>
      <li>An incremental index of folders of BVH, ASF/AMC, FBX, glTF and Collada files</li>
      <li>Export of motions as BVH, FBX and glTF for Maya, Blender, MotionBuilder, Unity and Unreal</li>
      <li>A command-line tool, motionsketch-cli, with JSON output for pipelines</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.motionsketch.motionsketch.desktop</launchable>
  <url type="homepage">https://github.com/motionsketch/MotionSketch</url>
  <url type="bugtracker">https://github.com/motionsketch/MotionSketch/issues</url>
  <screenshots>
    <screenshot type="default">
      <caption>A walk sketched in the storyboard and the matching clips as Motion Belts</caption>
      <image>https://raw.githubusercontent.com/motionsketch/MotionSketch/main/docs/screenshots/search-window.png</image>
    </screenshot>
  </screenshots>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <keywords>
    <keyword>animation</keyword>
    <keyword>motion capture</keyword>
    <keyword>mocap</keyword>
    <keyword>BVH</keyword>
    <keyword>sketch</keyword>
  </keywords>
  <provides>
    <binary>motionsketch</binary>
    <binary>motionsketch-cli</binary>
    <mediatype>application/x-motionsketch-project</mediatype>
    <mediatype>application/x-motionsketch-sketch</mediatype>
  </provides>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
    <control>tablet</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14">
      <description>
        <p>The first release.</p>
        <ul>
          <li>Storyboard of keyframe sketches on a timeline, split into segments; each drawing is read as a stick figure as you draw, and the search runs again in the background</li>
          <li>Matching clips per segment, best first, as Motion Belts with the matched part highlighted; a database browser with filter, sort and preview</li>
          <li>A 3D viewport (OpenGL) with orbit, pan and zoom, playback, scrubbing and the sketch beside the matched pose</li>
          <li>Motion generation: the chosen clips cut to their matched parts and blended in a node graph and on an output timeline, or composed automatically with Compose ▸ Generate Motion; export as BVH, FBX or glTF</li>
          <li>Projects (.msproj) with autosave and recovery after a crash</li>
          <li>A built-in demo library and a sample sketch for a first result in a minute</li>
          <li>Japanese and English user interface</li>
          <li>Readers for BVH, ASF/AMC, FBX, glTF and Collada; an incremental SQLite index of motion folders</li>
          <li>motionsketch-cli: info, convert, index, search, recognize, compose and demo-library commands with JSON output</li>
        </ul>
      </description>
    </release>
  </releases>
</component>
