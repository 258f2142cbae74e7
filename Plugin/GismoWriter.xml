<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="GismoWriter" class="vtkGismoWriter">
      <Documentation
        short_help="Writes B-spline solids as G+Smo XML."
        long_help="Writes control nets of B-spline solids as G+Smo XML TensorBSpline3 patches with their multipatch topology.">
        Writes every control net of the input (structured grids with field data Degrees,
        KnotsU, KnotsV, KnotsW) as a &lt;Geometry type="TensorBSpline3"&gt;, followed by a
        &lt;MultiPatch parDim="3"&gt; whose interfaces and boundary sides are computed by
        matching the patches' corner control points. Numbers are written with 17 significant
        digits, so reading the file back gives the same solids bit for bit. The file is
        written under a temporary name and renamed when complete.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet" />
          <DataType value="vtkStructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          B-spline solids: control nets as vtkStructuredGrid with field data Degrees, KnotsU,
          KnotsV, KnotsW, alone or as the blocks of a multiblock dataset.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>
          The G+Smo XML file to write.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
        default_values="1e-9" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Two patch sides form an interface when their four corner control points coincide
          within this tolerance times the diagonal of the solids' bounding box.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="xml" file_description="G+Smo XML B-spline solids" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
