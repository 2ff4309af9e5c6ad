<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.contact_atlas.ContactAtlas</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Contact Atlas</name>
  <summary>Contact state graphs between 3D curved objects</summary>
  <description>
    <p>
      Contact Atlas builds contact state graphs between two 3D curved objects, after Tang and Xiao,
      "Automatic Generation of High-level Contact State Space between 3D Curved Objects" (IJRR 2008).
      The desktop tool shows the objects and the contacts of a state in 3D beside the graph of states,
      and runs the generation in the background.
    </p>
  </description>
  <launchable type="desktop-id">contact-atlas.desktop</launchable>
  <provides>
    <binary>contact-atlas</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <content_rating type="oars-1.1"/>
</component>
