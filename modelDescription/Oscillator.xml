<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{90213cac-e35e-55f7-b746-b528ded2550f}" description="Mass-spring oscillator m x&apos;&apos; = -k x + F, force input held constant over a step and integrated exactly" version="0.1.0" generationTool="metachron-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Oscillator" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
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
    <ScalarVariable name="m" valueReference="0" description="Mass" causality="parameter" variability="fixed" initial="exact"><Real unit="kg" min="2.2250738585072014e-308" start="1.0"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="k" valueReference="1" description="Spring stiffness" causality="parameter" variability="fixed" initial="exact"><Real unit="N/m" min="2.2250738585072014e-308" start="4.0"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x0" valueReference="2" description="Initial position" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="1.0"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="v0" valueReference="3" description="Initial velocity" causality="parameter" variability="fixed" initial="exact"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="F" valueReference="4" description="External force on the mass" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x" valueReference="5" description="Position of the mass" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="v" valueReference="6" description="Velocity of the mass" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
