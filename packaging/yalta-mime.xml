<?xml version="1.0" encoding="UTF-8"?>
<!-- A YALTA plan is source text (S-expressions), hence text/x-yalta, a kind of text/plain:
     a file manager opens it in yalta-studio and still offers the text editors. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="text/x-yalta">
    <comment>YALTA plan</comment>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.yalta"/>
  </mime-type>
</mime-info>
