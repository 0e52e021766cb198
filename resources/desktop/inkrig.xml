<?xml version="1.0" encoding="UTF-8"?>
<!-- Inkrig projects (.inkrig): JSON whose "format" is "inkrig-project". Installed into
     share/mime/packages, so desktops open them with Inkrig Studio (inkrig-studio.desktop). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-inkrig-project">
    <comment>Inkrig project</comment>
    <sub-class-of type="application/json"/>
    <icon name="inkrig"/>
    <glob pattern="*.inkrig"/>
    <magic priority="60">
      <match type="string" value="&quot;inkrig-project&quot;" offset="0:256"/>
    </magic>
  </mime-type>
</mime-info>
