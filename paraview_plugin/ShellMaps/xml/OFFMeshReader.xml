<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ShellMapsOFFMeshReader" class="vtkOFFMeshReader" label="ShellMaps OFF Mesh Reader">
      <Documentation short_help="Read a .off triangle mesh for shell generation.">
        Reads an OFF (Object File Format) polygon mesh; polygons are fan-triangulated. Comments and the COFF/NOFF header variants are accepted.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .off file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="ShellMaps OFF mesh" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
