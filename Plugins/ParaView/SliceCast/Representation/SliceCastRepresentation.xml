<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- ParaView's volume representation of image data, with SliceCast's mapper: every
         property of UniformGridVolumeRepresentation, and SliceCast's own. -->
    <RepresentationProxy name="SliceCastVolumeRepresentation"
      class="vtkSliceCastVolumeRepresentation"
      processes="client|renderserver|dataserver"
      base_proxygroup="representations"
      base_proxyname="UniformGridVolumeRepresentation">
      <Documentation short_help="Volume rendering by SliceCast (CPU)">
        Image data drawn by vtkSliceCastVolumeMapper: object-order ray casting with 2D
        resampling on the CPU, in every rank for its own piece.
      </Documentation>
      <IntVectorProperty name="SliceCastThreads"
        command="SetNumberOfThreads"
        number_of_elements="1"
        default_values="0">
        <IntRangeDomain name="range" min="0" max="256" />
        <Documentation>
          Threads each rank renders with; 0 takes one per hardware thread. With several
          ranks on one machine, give each its share of the cores.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SliceCastSampleDistance"
        command="SetSampleDistance"
        number_of_elements="1"
        default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The most a ray's samples lie apart, in the data's units (as the fixed-point
          mapper's SampleDistance); 0 samples on the slices only.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SliceCastEarlyRayTermination"
        command="SetEarlyRayTermination"
        number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Stop each ray where it is opaque.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SliceCastPreIntegration"
        command="SetPreIntegration"
        number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Pre-integrated classification of the segments between samples (composite, one
          component).
        </Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <!-- The representation as a type of the image data's representation, "SliceCast Volume",
         beside "Volume", sharing the volume's properties. -->
    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="SliceCastVolumeRepresentation" text="SliceCast Volume" />
      <SubProxy>
        <Proxy name="SliceCastVolumeRepresentation"
          proxygroup="representations"
          proxyname="SliceCastVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <Property name="SliceCastThreads" />
          <Property name="SliceCastSampleDistance" />
          <Property name="SliceCastEarlyRayTermination" />
          <Property name="SliceCastPreIntegration" />
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
