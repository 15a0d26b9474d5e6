<?xml version="1.0" encoding="UTF-8"?>
<!-- The MIME type of a Prehensile project: *.grasp.json files, a kind of JSON (not all of it). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-prehensile-grasp+json">
    <comment>Prehensile grasp project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="prehensile"/>
    <glob pattern="*.grasp.json" weight="60"/>
  </mime-type>
</mime-info>
