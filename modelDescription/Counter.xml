<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Counter" guid="{37d25a2c-d4f4-53fb-ac4c-a915b6de70cf}" description="Step counter with Integer and Boolean inputs and outputs" version="0.1.0" generationTool="metachron-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Counter" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <LogCategories>
    <Category name="logEvents" description="Informational messages of the model"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (always logged)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard, rejected steps (always logged)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="increment" valueReference="0" description="Added to the count at every enabled step" causality="input" variability="discrete"><Integer start="1"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="enabled" valueReference="1" description="Whether steps count" causality="input" variability="discrete"><Boolean start="true"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="count" valueReference="2" description="Sum of the increments of the enabled steps" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="even" valueReference="3" description="Whether the count is even" causality="output" variability="discrete" initial="calculated"><Boolean/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="phase" valueReference="4" description="The count modulo 3, plus 1 (1, 2, 3)" causality="output" variability="discrete" initial="calculated"><Integer min="1" max="3"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x" valueReference="5" description="The count as a Real" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
