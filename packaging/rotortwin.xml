<?xml version="1.0" encoding="UTF-8"?>
<!-- File types of RotorTwin (shared-mime-info). Both are JSON documents told apart by their
     double extension; see docs/model-format.md for the model format. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-rotortwin-model">
    <sub-class-of type="application/json"/>
    <comment>RotorTwin rotor model</comment>
    <comment xml:lang="nb">RotorTwin-rotormodell</comment>
    <icon name="application-x-rotortwin-model"/>
    <glob pattern="*.rotor.json" weight="60"/>
  </mime-type>
  <mime-type type="application/x-rotortwin-project">
    <sub-class-of type="application/json"/>
    <comment>RotorTwin project</comment>
    <comment xml:lang="nb">RotorTwin-prosjekt</comment>
    <icon name="application-x-rotortwin-project"/>
    <glob pattern="*.rotortwin.json" weight="60"/>
    <glob pattern="*.rtproj"/>
  </mime-type>
</mime-info>
