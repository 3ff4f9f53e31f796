<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Damper" guid="{bcae3b3d-c402-5b60-a5ae-7020f5092229}" description="Linear damper F = -c v with velocity input (direct feedthrough)" version="0.1.0" generationTool="metachron-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Damper" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages of the model"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (always logged)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard, rejected steps (always logged)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="c" valueReference="0" description="Damping coefficient" causality="parameter" variability="fixed" initial="exact"><Real unit="N.s/m" min="0.0" start="0.5"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="v" valueReference="1" description="Velocity of the damped body" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="F" valueReference="2" description="Damping force on the body, -c v" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="E" valueReference="3" description="Energy dissipated since the start" causality="output" variability="continuous" initial="calculated"><Real unit="J"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="2"/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
