<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- fxplorer graph files (docs/graph-format.md): JSON whose top level says
     "format": "fxplorer-graph". Their names end in .json like any JSON file, so the type
     is told by content: a subclass of application/json, which file managers prefer over
     the name's match because the content is the more specific type. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-fxplorer-graph">
    <comment>fxplorer graph</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.fxgraph.json" weight="60"/>
    <magic priority="80">
      <match type="string" value="&quot;format&quot;: &quot;fxplorer-graph&quot;" offset="0:256"/>
      <match type="string" value="&quot;format&quot;:&quot;fxplorer-graph&quot;" offset="0:256"/>
    </magic>
  </mime-type>
</mime-info>
