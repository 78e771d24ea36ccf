<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-overunder-scene">
    <comment>Overunder scene</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.ovu"/>
    <magic priority="60">
      <match type="string" value="&quot;format&quot;: &quot;overunder-scene&quot;" offset="0:64"/>
    </magic>
  </mime-type>
</mime-info>
