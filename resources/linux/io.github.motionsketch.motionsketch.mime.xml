<?xml version="1.0" encoding="UTF-8"?>
<!-- MIME types of MotionSketch's own files (DESIGN.md, "File formats"). Installed into
     share/mime/packages/; Debian's shared-mime-info trigger updates the database. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-motionsketch-project">
    <comment>MotionSketch project</comment>
    <comment xml:lang="ja">MotionSketch プロジェクト</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="x-office-document"/>
    <glob pattern="*.msproj"/>
  </mime-type>
  <!-- A sketch is a plain .json file; it is told apart by its "format" member. -->
  <mime-type type="application/x-motionsketch-sketch">
    <comment>MotionSketch sketch</comment>
    <comment xml:lang="ja">MotionSketch スケッチ</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="image-x-generic"/>
    <magic priority="80">
      <match type="string" value="&quot;motionsketch-sketch&quot;" offset="0:256"/>
    </magic>
  </mime-type>
</mime-info>
