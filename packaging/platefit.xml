<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types platefit opens that the shared MIME database does not know:
     its plans, and the CT volume formats it reads (STL and OBJ are model/stl
     and model/obj there). Installed as share/mime/packages/platefit.xml. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-platefit-plan+json">
    <comment>platefit plan</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="platefit"/>
    <!-- The viewer names a bone's plan BONE_plan.json; any other name is
         recognised by the plan's first key (platefit writes its keys sorted, so
         "format" comes first), with or without a space after the colon. -->
    <glob pattern="*_plan.json"/>
    <magic priority="80">
      <match type="string" offset="0:64" value="&quot;format&quot;: &quot;platefit-plan&quot;"/>
      <match type="string" offset="0:64" value="&quot;format&quot;:&quot;platefit-plan&quot;"/>
    </magic>
  </mime-type>
  <mime-type type="image/x-nrrd">
    <comment>NRRD volume</comment>
    <glob pattern="*.nrrd"/>
    <glob pattern="*.nhdr"/>
    <magic priority="50">
      <match type="string" offset="0" value="NRRD000"/>
    </magic>
  </mime-type>
  <mime-type type="image/x-nifti">
    <comment>NIfTI-1 volume</comment>
    <glob pattern="*.nii"/>
    <glob pattern="*.nii.gz"/>
    <magic priority="50">
      <match type="string" offset="344" value="n+1\0"/>
    </magic>
  </mime-type>
  <mime-type type="image/x-metaimage">
    <comment>MetaImage volume</comment>
    <glob pattern="*.mhd"/>
    <glob pattern="*.mha"/>
  </mime-type>
</mime-info>
