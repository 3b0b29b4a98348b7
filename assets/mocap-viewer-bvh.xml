<?xml version="1.0" encoding="UTF-8"?>
<!-- The shared-MIME entry for Biovision Hierarchy motion files (.bvh): installed into
     share/mime/packages so that file managers know the type and open it with mocap-viewer. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="text/x-bvh">
    <comment>BVH motion capture</comment>
    <acronym>BVH</acronym>
    <expanded-acronym>Biovision Hierarchy</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.bvh"/>
    <magic priority="50">
      <match type="string" value="HIERARCHY" offset="0"/>
    </magic>
  </mime-type>
</mime-info>
