<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FilamentRow8" guid="{3d7a22d9-5c81-5156-850d-12dbf5f13166}" description="Row of 8 elastic cilia (21 nodes each), clamped at the epithelium and driven by a travelling active moment; structural side of the metachron cilia interface" version="0.1.0" generationTool="metachron-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FilamentRow8" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages of the model"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (always logged)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard, rejected steps (always logged)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.35714285714285715" stepSize="0.00035714285714285714"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="cilium[1].base[1]" valueReference="0" description="Base position on the epithelium (x = 0) of cilium 1" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="cilium[1].base[2]" valueReference="1" description="Base position on the epithelium (x = 0) of cilium 1" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="cilium[1].base[3]" valueReference="2" description="Base position on the epithelium (x = 0) of cilium 1" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="cilium[1].phi" valueReference="3" description="Phase phi of the active forcing, eq. (12) of cilium 1" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="cilium[1].theta0" valueReference="4" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 1" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="cilium[1].Frest[1,1]" valueReference="5" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cilium[1].Frest[1,2]" valueReference="6" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="cilium[1].Frest[1,3]" valueReference="7" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="cilium[1].Frest[2,1]" valueReference="8" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="cilium[1].Frest[2,2]" valueReference="9" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="cilium[1].Frest[2,3]" valueReference="10" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="cilium[1].Frest[3,1]" valueReference="11" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="cilium[1].Frest[3,2]" valueReference="12" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="cilium[1].Frest[3,3]" valueReference="13" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="cilium[1].Frest[4,1]" valueReference="14" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="cilium[1].Frest[4,2]" valueReference="15" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="cilium[1].Frest[4,3]" valueReference="16" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="cilium[1].Frest[5,1]" valueReference="17" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cilium[1].Frest[5,2]" valueReference="18" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cilium[1].Frest[5,3]" valueReference="19" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cilium[1].Frest[6,1]" valueReference="20" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cilium[1].Frest[6,2]" valueReference="21" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cilium[1].Frest[6,3]" valueReference="22" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="cilium[1].Frest[7,1]" valueReference="23" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="cilium[1].Frest[7,2]" valueReference="24" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="cilium[1].Frest[7,3]" valueReference="25" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="cilium[1].Frest[8,1]" valueReference="26" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="cilium[1].Frest[8,2]" valueReference="27" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cilium[1].Frest[8,3]" valueReference="28" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="cilium[1].Frest[9,1]" valueReference="29" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="cilium[1].Frest[9,2]" valueReference="30" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="cilium[1].Frest[9,3]" valueReference="31" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="cilium[1].Frest[10,1]" valueReference="32" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="cilium[1].Frest[10,2]" valueReference="33" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="cilium[1].Frest[10,3]" valueReference="34" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="cilium[1].Frest[11,1]" valueReference="35" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="cilium[1].Frest[11,2]" valueReference="36" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="cilium[1].Frest[11,3]" valueReference="37" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="cilium[1].Frest[12,1]" valueReference="38" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="cilium[1].Frest[12,2]" valueReference="39" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="cilium[1].Frest[12,3]" valueReference="40" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="cilium[1].Frest[13,1]" valueReference="41" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="cilium[1].Frest[13,2]" valueReference="42" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="cilium[1].Frest[13,3]" valueReference="43" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cilium[1].Frest[14,1]" valueReference="44" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="cilium[1].Frest[14,2]" valueReference="45" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="cilium[1].Frest[14,3]" valueReference="46" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="cilium[1].Frest[15,1]" valueReference="47" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="cilium[1].Frest[15,2]" valueReference="48" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="cilium[1].Frest[15,3]" valueReference="49" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="cilium[1].Frest[16,1]" valueReference="50" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="cilium[1].Frest[16,2]" valueReference="51" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="cilium[1].Frest[16,3]" valueReference="52" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="cilium[1].Frest[17,1]" valueReference="53" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="cilium[1].Frest[17,2]" valueReference="54" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="cilium[1].Frest[17,3]" valueReference="55" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="cilium[1].Frest[18,1]" valueReference="56" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="cilium[1].Frest[18,2]" valueReference="57" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="cilium[1].Frest[18,3]" valueReference="58" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="cilium[1].Frest[19,1]" valueReference="59" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="cilium[1].Frest[19,2]" valueReference="60" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="cilium[1].Frest[19,3]" valueReference="61" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="cilium[1].Frest[20,1]" valueReference="62" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="cilium[1].Frest[20,2]" valueReference="63" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="cilium[1].Frest[20,3]" valueReference="64" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="cilium[1].Frest[21,1]" valueReference="65" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="cilium[1].Frest[21,2]" valueReference="66" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="cilium[1].Frest[21,3]" valueReference="67" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="cilium[1].R[1,1,1]" valueReference="68" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="cilium[1].R[1,1,2]" valueReference="69" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="cilium[1].R[1,1,3]" valueReference="70" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="cilium[1].R[1,2,1]" valueReference="71" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="cilium[1].R[1,2,2]" valueReference="72" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="cilium[1].R[1,2,3]" valueReference="73" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="cilium[1].R[1,3,1]" valueReference="74" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="cilium[1].R[1,3,2]" valueReference="75" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="cilium[1].R[1,3,3]" valueReference="76" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="cilium[1].R[2,1,1]" valueReference="77" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="cilium[1].R[2,1,2]" valueReference="78" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="cilium[1].R[2,1,3]" valueReference="79" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="cilium[1].R[2,2,1]" valueReference="80" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="cilium[1].R[2,2,2]" valueReference="81" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="cilium[1].R[2,2,3]" valueReference="82" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="cilium[1].R[2,3,1]" valueReference="83" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="cilium[1].R[2,3,2]" valueReference="84" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="cilium[1].R[2,3,3]" valueReference="85" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="cilium[1].R[3,1,1]" valueReference="86" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="cilium[1].R[3,1,2]" valueReference="87" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="cilium[1].R[3,1,3]" valueReference="88" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="cilium[1].R[3,2,1]" valueReference="89" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="cilium[1].R[3,2,2]" valueReference="90" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="cilium[1].R[3,2,3]" valueReference="91" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="cilium[1].R[3,3,1]" valueReference="92" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="cilium[1].R[3,3,2]" valueReference="93" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="cilium[1].R[3,3,3]" valueReference="94" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="cilium[1].R[4,1,1]" valueReference="95" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="cilium[1].R[4,1,2]" valueReference="96" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="cilium[1].R[4,1,3]" valueReference="97" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="cilium[1].R[4,2,1]" valueReference="98" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="cilium[1].R[4,2,2]" valueReference="99" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="cilium[1].R[4,2,3]" valueReference="100" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="cilium[1].R[4,3,1]" valueReference="101" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="cilium[1].R[4,3,2]" valueReference="102" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="cilium[1].R[4,3,3]" valueReference="103" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="cilium[1].R[5,1,1]" valueReference="104" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="cilium[1].R[5,1,2]" valueReference="105" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="cilium[1].R[5,1,3]" valueReference="106" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="cilium[1].R[5,2,1]" valueReference="107" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="cilium[1].R[5,2,2]" valueReference="108" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="cilium[1].R[5,2,3]" valueReference="109" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="cilium[1].R[5,3,1]" valueReference="110" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="cilium[1].R[5,3,2]" valueReference="111" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="cilium[1].R[5,3,3]" valueReference="112" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="cilium[1].R[6,1,1]" valueReference="113" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="cilium[1].R[6,1,2]" valueReference="114" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="cilium[1].R[6,1,3]" valueReference="115" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="cilium[1].R[6,2,1]" valueReference="116" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="cilium[1].R[6,2,2]" valueReference="117" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="cilium[1].R[6,2,3]" valueReference="118" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="cilium[1].R[6,3,1]" valueReference="119" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="cilium[1].R[6,3,2]" valueReference="120" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="cilium[1].R[6,3,3]" valueReference="121" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="cilium[1].R[7,1,1]" valueReference="122" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="cilium[1].R[7,1,2]" valueReference="123" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="cilium[1].R[7,1,3]" valueReference="124" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="cilium[1].R[7,2,1]" valueReference="125" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="cilium[1].R[7,2,2]" valueReference="126" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="cilium[1].R[7,2,3]" valueReference="127" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="cilium[1].R[7,3,1]" valueReference="128" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="cilium[1].R[7,3,2]" valueReference="129" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="cilium[1].R[7,3,3]" valueReference="130" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="cilium[1].R[8,1,1]" valueReference="131" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="cilium[1].R[8,1,2]" valueReference="132" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="cilium[1].R[8,1,3]" valueReference="133" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="cilium[1].R[8,2,1]" valueReference="134" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="cilium[1].R[8,2,2]" valueReference="135" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="cilium[1].R[8,2,3]" valueReference="136" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="cilium[1].R[8,3,1]" valueReference="137" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="cilium[1].R[8,3,2]" valueReference="138" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="cilium[1].R[8,3,3]" valueReference="139" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="cilium[1].R[9,1,1]" valueReference="140" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="cilium[1].R[9,1,2]" valueReference="141" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="cilium[1].R[9,1,3]" valueReference="142" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="cilium[1].R[9,2,1]" valueReference="143" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="cilium[1].R[9,2,2]" valueReference="144" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="cilium[1].R[9,2,3]" valueReference="145" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="cilium[1].R[9,3,1]" valueReference="146" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="cilium[1].R[9,3,2]" valueReference="147" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="cilium[1].R[9,3,3]" valueReference="148" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="cilium[1].R[10,1,1]" valueReference="149" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="cilium[1].R[10,1,2]" valueReference="150" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="cilium[1].R[10,1,3]" valueReference="151" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="cilium[1].R[10,2,1]" valueReference="152" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="cilium[1].R[10,2,2]" valueReference="153" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="cilium[1].R[10,2,3]" valueReference="154" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="cilium[1].R[10,3,1]" valueReference="155" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="cilium[1].R[10,3,2]" valueReference="156" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="cilium[1].R[10,3,3]" valueReference="157" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="cilium[1].R[11,1,1]" valueReference="158" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="cilium[1].R[11,1,2]" valueReference="159" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="cilium[1].R[11,1,3]" valueReference="160" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="cilium[1].R[11,2,1]" valueReference="161" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="cilium[1].R[11,2,2]" valueReference="162" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="cilium[1].R[11,2,3]" valueReference="163" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="cilium[1].R[11,3,1]" valueReference="164" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="cilium[1].R[11,3,2]" valueReference="165" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="cilium[1].R[11,3,3]" valueReference="166" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="cilium[1].R[12,1,1]" valueReference="167" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="cilium[1].R[12,1,2]" valueReference="168" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="cilium[1].R[12,1,3]" valueReference="169" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="cilium[1].R[12,2,1]" valueReference="170" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="cilium[1].R[12,2,2]" valueReference="171" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="cilium[1].R[12,2,3]" valueReference="172" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="cilium[1].R[12,3,1]" valueReference="173" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="cilium[1].R[12,3,2]" valueReference="174" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="cilium[1].R[12,3,3]" valueReference="175" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="cilium[1].R[13,1,1]" valueReference="176" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="cilium[1].R[13,1,2]" valueReference="177" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="cilium[1].R[13,1,3]" valueReference="178" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="cilium[1].R[13,2,1]" valueReference="179" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="cilium[1].R[13,2,2]" valueReference="180" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="cilium[1].R[13,2,3]" valueReference="181" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="cilium[1].R[13,3,1]" valueReference="182" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="cilium[1].R[13,3,2]" valueReference="183" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="cilium[1].R[13,3,3]" valueReference="184" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="cilium[1].R[14,1,1]" valueReference="185" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="cilium[1].R[14,1,2]" valueReference="186" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="cilium[1].R[14,1,3]" valueReference="187" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="cilium[1].R[14,2,1]" valueReference="188" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="cilium[1].R[14,2,2]" valueReference="189" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="cilium[1].R[14,2,3]" valueReference="190" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="cilium[1].R[14,3,1]" valueReference="191" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="cilium[1].R[14,3,2]" valueReference="192" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="cilium[1].R[14,3,3]" valueReference="193" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="cilium[1].R[15,1,1]" valueReference="194" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="cilium[1].R[15,1,2]" valueReference="195" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="cilium[1].R[15,1,3]" valueReference="196" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="cilium[1].R[15,2,1]" valueReference="197" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="cilium[1].R[15,2,2]" valueReference="198" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="cilium[1].R[15,2,3]" valueReference="199" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="cilium[1].R[15,3,1]" valueReference="200" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="cilium[1].R[15,3,2]" valueReference="201" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="cilium[1].R[15,3,3]" valueReference="202" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="cilium[1].R[16,1,1]" valueReference="203" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="cilium[1].R[16,1,2]" valueReference="204" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="cilium[1].R[16,1,3]" valueReference="205" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="cilium[1].R[16,2,1]" valueReference="206" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="cilium[1].R[16,2,2]" valueReference="207" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="cilium[1].R[16,2,3]" valueReference="208" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="cilium[1].R[16,3,1]" valueReference="209" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="cilium[1].R[16,3,2]" valueReference="210" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="cilium[1].R[16,3,3]" valueReference="211" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="cilium[1].R[17,1,1]" valueReference="212" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="cilium[1].R[17,1,2]" valueReference="213" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="cilium[1].R[17,1,3]" valueReference="214" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="cilium[1].R[17,2,1]" valueReference="215" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="cilium[1].R[17,2,2]" valueReference="216" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="cilium[1].R[17,2,3]" valueReference="217" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="cilium[1].R[17,3,1]" valueReference="218" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="cilium[1].R[17,3,2]" valueReference="219" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="cilium[1].R[17,3,3]" valueReference="220" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="cilium[1].R[18,1,1]" valueReference="221" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="cilium[1].R[18,1,2]" valueReference="222" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="cilium[1].R[18,1,3]" valueReference="223" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="cilium[1].R[18,2,1]" valueReference="224" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="cilium[1].R[18,2,2]" valueReference="225" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="cilium[1].R[18,2,3]" valueReference="226" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="cilium[1].R[18,3,1]" valueReference="227" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="cilium[1].R[18,3,2]" valueReference="228" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="cilium[1].R[18,3,3]" valueReference="229" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="cilium[1].R[19,1,1]" valueReference="230" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="cilium[1].R[19,1,2]" valueReference="231" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="cilium[1].R[19,1,3]" valueReference="232" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="cilium[1].R[19,2,1]" valueReference="233" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="cilium[1].R[19,2,2]" valueReference="234" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="cilium[1].R[19,2,3]" valueReference="235" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="cilium[1].R[19,3,1]" valueReference="236" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="cilium[1].R[19,3,2]" valueReference="237" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="cilium[1].R[19,3,3]" valueReference="238" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="cilium[1].R[20,1,1]" valueReference="239" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="cilium[1].R[20,1,2]" valueReference="240" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="cilium[1].R[20,1,3]" valueReference="241" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="cilium[1].R[20,2,1]" valueReference="242" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="cilium[1].R[20,2,2]" valueReference="243" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="cilium[1].R[20,2,3]" valueReference="244" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="cilium[1].R[20,3,1]" valueReference="245" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="cilium[1].R[20,3,2]" valueReference="246" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="cilium[1].R[20,3,3]" valueReference="247" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="cilium[1].R[21,1,1]" valueReference="248" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="cilium[1].R[21,1,2]" valueReference="249" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="cilium[1].R[21,1,3]" valueReference="250" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="cilium[1].R[21,2,1]" valueReference="251" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="cilium[1].R[21,2,2]" valueReference="252" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="cilium[1].R[21,2,3]" valueReference="253" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="cilium[1].R[21,3,1]" valueReference="254" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="cilium[1].R[21,3,2]" valueReference="255" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="cilium[1].R[21,3,3]" valueReference="256" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="cilium[1].r[1,1]" valueReference="257" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="cilium[1].r[1,2]" valueReference="258" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="cilium[1].r[1,3]" valueReference="259" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="cilium[1].r[2,1]" valueReference="260" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="cilium[1].r[2,2]" valueReference="261" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="cilium[1].r[2,3]" valueReference="262" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="cilium[1].r[3,1]" valueReference="263" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="cilium[1].r[3,2]" valueReference="264" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="cilium[1].r[3,3]" valueReference="265" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="cilium[1].r[4,1]" valueReference="266" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="cilium[1].r[4,2]" valueReference="267" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="cilium[1].r[4,3]" valueReference="268" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="cilium[1].r[5,1]" valueReference="269" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="cilium[1].r[5,2]" valueReference="270" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="cilium[1].r[5,3]" valueReference="271" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="cilium[1].r[6,1]" valueReference="272" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="cilium[1].r[6,2]" valueReference="273" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="cilium[1].r[6,3]" valueReference="274" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="cilium[1].r[7,1]" valueReference="275" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="cilium[1].r[7,2]" valueReference="276" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="cilium[1].r[7,3]" valueReference="277" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="cilium[1].r[8,1]" valueReference="278" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="cilium[1].r[8,2]" valueReference="279" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="cilium[1].r[8,3]" valueReference="280" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="cilium[1].r[9,1]" valueReference="281" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="cilium[1].r[9,2]" valueReference="282" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="cilium[1].r[9,3]" valueReference="283" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="cilium[1].r[10,1]" valueReference="284" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="cilium[1].r[10,2]" valueReference="285" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="cilium[1].r[10,3]" valueReference="286" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="cilium[1].r[11,1]" valueReference="287" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="cilium[1].r[11,2]" valueReference="288" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="cilium[1].r[11,3]" valueReference="289" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="cilium[1].r[12,1]" valueReference="290" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="cilium[1].r[12,2]" valueReference="291" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="cilium[1].r[12,3]" valueReference="292" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="cilium[1].r[13,1]" valueReference="293" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="cilium[1].r[13,2]" valueReference="294" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="cilium[1].r[13,3]" valueReference="295" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="cilium[1].r[14,1]" valueReference="296" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="cilium[1].r[14,2]" valueReference="297" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="cilium[1].r[14,3]" valueReference="298" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="cilium[1].r[15,1]" valueReference="299" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="cilium[1].r[15,2]" valueReference="300" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="cilium[1].r[15,3]" valueReference="301" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="cilium[1].r[16,1]" valueReference="302" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="cilium[1].r[16,2]" valueReference="303" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="cilium[1].r[16,3]" valueReference="304" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="cilium[1].r[17,1]" valueReference="305" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="cilium[1].r[17,2]" valueReference="306" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="cilium[1].r[17,3]" valueReference="307" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="cilium[1].r[18,1]" valueReference="308" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="cilium[1].r[18,2]" valueReference="309" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="cilium[1].r[18,3]" valueReference="310" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="cilium[1].r[19,1]" valueReference="311" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="cilium[1].r[19,2]" valueReference="312" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="cilium[1].r[19,3]" valueReference="313" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="cilium[1].r[20,1]" valueReference="314" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="cilium[1].r[20,2]" valueReference="315" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="cilium[1].r[20,3]" valueReference="316" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="cilium[1].r[21,1]" valueReference="317" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="cilium[1].r[21,2]" valueReference="318" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="cilium[1].r[21,3]" valueReference="319" description="Node position of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="cilium[1].v[1,1]" valueReference="320" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="cilium[1].v[1,2]" valueReference="321" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="cilium[1].v[1,3]" valueReference="322" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="cilium[1].v[2,1]" valueReference="323" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="cilium[1].v[2,2]" valueReference="324" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="cilium[1].v[2,3]" valueReference="325" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="cilium[1].v[3,1]" valueReference="326" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="cilium[1].v[3,2]" valueReference="327" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="cilium[1].v[3,3]" valueReference="328" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="cilium[1].v[4,1]" valueReference="329" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="cilium[1].v[4,2]" valueReference="330" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="cilium[1].v[4,3]" valueReference="331" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="cilium[1].v[5,1]" valueReference="332" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="cilium[1].v[5,2]" valueReference="333" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="cilium[1].v[5,3]" valueReference="334" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="cilium[1].v[6,1]" valueReference="335" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="cilium[1].v[6,2]" valueReference="336" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="cilium[1].v[6,3]" valueReference="337" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="cilium[1].v[7,1]" valueReference="338" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="cilium[1].v[7,2]" valueReference="339" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="cilium[1].v[7,3]" valueReference="340" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="cilium[1].v[8,1]" valueReference="341" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="cilium[1].v[8,2]" valueReference="342" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="cilium[1].v[8,3]" valueReference="343" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="cilium[1].v[9,1]" valueReference="344" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="cilium[1].v[9,2]" valueReference="345" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="cilium[1].v[9,3]" valueReference="346" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="cilium[1].v[10,1]" valueReference="347" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="cilium[1].v[10,2]" valueReference="348" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="cilium[1].v[10,3]" valueReference="349" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="cilium[1].v[11,1]" valueReference="350" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="cilium[1].v[11,2]" valueReference="351" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="cilium[1].v[11,3]" valueReference="352" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="cilium[1].v[12,1]" valueReference="353" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="cilium[1].v[12,2]" valueReference="354" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="cilium[1].v[12,3]" valueReference="355" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="cilium[1].v[13,1]" valueReference="356" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="cilium[1].v[13,2]" valueReference="357" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="cilium[1].v[13,3]" valueReference="358" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="cilium[1].v[14,1]" valueReference="359" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="cilium[1].v[14,2]" valueReference="360" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="cilium[1].v[14,3]" valueReference="361" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="cilium[1].v[15,1]" valueReference="362" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="cilium[1].v[15,2]" valueReference="363" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="cilium[1].v[15,3]" valueReference="364" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="cilium[1].v[16,1]" valueReference="365" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="cilium[1].v[16,2]" valueReference="366" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="cilium[1].v[16,3]" valueReference="367" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="cilium[1].v[17,1]" valueReference="368" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="cilium[1].v[17,2]" valueReference="369" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="cilium[1].v[17,3]" valueReference="370" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="cilium[1].v[18,1]" valueReference="371" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="cilium[1].v[18,2]" valueReference="372" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="cilium[1].v[18,3]" valueReference="373" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="cilium[1].v[19,1]" valueReference="374" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="cilium[1].v[19,2]" valueReference="375" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="cilium[1].v[19,3]" valueReference="376" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="cilium[1].v[20,1]" valueReference="377" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="cilium[1].v[20,2]" valueReference="378" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="cilium[1].v[20,3]" valueReference="379" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="cilium[1].v[21,1]" valueReference="380" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="cilium[1].v[21,2]" valueReference="381" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="cilium[1].v[21,3]" valueReference="382" description="Node velocity of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="cilium[1].phase" valueReference="383" description="Beat phase omega t - phi, unwrapped of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="cilium[1].power" valueReference="384" description="Mechanical power of the active forcing of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="cilium[2].base[1]" valueReference="385" description="Base position on the epithelium (x = 0) of cilium 2" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="cilium[2].base[2]" valueReference="386" description="Base position on the epithelium (x = 0) of cilium 2" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="2e-6"/></ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="cilium[2].base[3]" valueReference="387" description="Base position on the epithelium (x = 0) of cilium 2" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="cilium[2].phi" valueReference="388" description="Phase phi of the active forcing, eq. (12) of cilium 2" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.7853981633974483"/></ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="cilium[2].theta0" valueReference="389" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 2" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="cilium[2].Frest[1,1]" valueReference="390" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="cilium[2].Frest[1,2]" valueReference="391" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="cilium[2].Frest[1,3]" valueReference="392" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="cilium[2].Frest[2,1]" valueReference="393" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="cilium[2].Frest[2,2]" valueReference="394" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="cilium[2].Frest[2,3]" valueReference="395" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="cilium[2].Frest[3,1]" valueReference="396" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="cilium[2].Frest[3,2]" valueReference="397" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="cilium[2].Frest[3,3]" valueReference="398" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="cilium[2].Frest[4,1]" valueReference="399" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="cilium[2].Frest[4,2]" valueReference="400" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="cilium[2].Frest[4,3]" valueReference="401" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="cilium[2].Frest[5,1]" valueReference="402" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="cilium[2].Frest[5,2]" valueReference="403" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="cilium[2].Frest[5,3]" valueReference="404" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="cilium[2].Frest[6,1]" valueReference="405" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="cilium[2].Frest[6,2]" valueReference="406" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="cilium[2].Frest[6,3]" valueReference="407" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="cilium[2].Frest[7,1]" valueReference="408" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="cilium[2].Frest[7,2]" valueReference="409" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="cilium[2].Frest[7,3]" valueReference="410" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="cilium[2].Frest[8,1]" valueReference="411" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="cilium[2].Frest[8,2]" valueReference="412" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="cilium[2].Frest[8,3]" valueReference="413" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="cilium[2].Frest[9,1]" valueReference="414" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="cilium[2].Frest[9,2]" valueReference="415" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="cilium[2].Frest[9,3]" valueReference="416" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="cilium[2].Frest[10,1]" valueReference="417" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="cilium[2].Frest[10,2]" valueReference="418" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="cilium[2].Frest[10,3]" valueReference="419" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="cilium[2].Frest[11,1]" valueReference="420" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="cilium[2].Frest[11,2]" valueReference="421" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="cilium[2].Frest[11,3]" valueReference="422" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="cilium[2].Frest[12,1]" valueReference="423" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="cilium[2].Frest[12,2]" valueReference="424" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="cilium[2].Frest[12,3]" valueReference="425" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="cilium[2].Frest[13,1]" valueReference="426" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="cilium[2].Frest[13,2]" valueReference="427" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="cilium[2].Frest[13,3]" valueReference="428" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="cilium[2].Frest[14,1]" valueReference="429" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="cilium[2].Frest[14,2]" valueReference="430" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="cilium[2].Frest[14,3]" valueReference="431" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="cilium[2].Frest[15,1]" valueReference="432" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="cilium[2].Frest[15,2]" valueReference="433" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="cilium[2].Frest[15,3]" valueReference="434" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="cilium[2].Frest[16,1]" valueReference="435" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="cilium[2].Frest[16,2]" valueReference="436" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="cilium[2].Frest[16,3]" valueReference="437" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="cilium[2].Frest[17,1]" valueReference="438" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="cilium[2].Frest[17,2]" valueReference="439" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="cilium[2].Frest[17,3]" valueReference="440" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="cilium[2].Frest[18,1]" valueReference="441" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="cilium[2].Frest[18,2]" valueReference="442" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="cilium[2].Frest[18,3]" valueReference="443" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="cilium[2].Frest[19,1]" valueReference="444" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="cilium[2].Frest[19,2]" valueReference="445" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="cilium[2].Frest[19,3]" valueReference="446" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="cilium[2].Frest[20,1]" valueReference="447" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="cilium[2].Frest[20,2]" valueReference="448" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="cilium[2].Frest[20,3]" valueReference="449" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="cilium[2].Frest[21,1]" valueReference="450" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="cilium[2].Frest[21,2]" valueReference="451" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="cilium[2].Frest[21,3]" valueReference="452" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 2" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="cilium[2].R[1,1,1]" valueReference="453" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="cilium[2].R[1,1,2]" valueReference="454" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="cilium[2].R[1,1,3]" valueReference="455" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="cilium[2].R[1,2,1]" valueReference="456" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="cilium[2].R[1,2,2]" valueReference="457" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="cilium[2].R[1,2,3]" valueReference="458" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="cilium[2].R[1,3,1]" valueReference="459" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="cilium[2].R[1,3,2]" valueReference="460" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="cilium[2].R[1,3,3]" valueReference="461" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="cilium[2].R[2,1,1]" valueReference="462" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="cilium[2].R[2,1,2]" valueReference="463" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="cilium[2].R[2,1,3]" valueReference="464" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="cilium[2].R[2,2,1]" valueReference="465" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="cilium[2].R[2,2,2]" valueReference="466" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="cilium[2].R[2,2,3]" valueReference="467" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="cilium[2].R[2,3,1]" valueReference="468" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="cilium[2].R[2,3,2]" valueReference="469" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="cilium[2].R[2,3,3]" valueReference="470" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="cilium[2].R[3,1,1]" valueReference="471" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="cilium[2].R[3,1,2]" valueReference="472" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="cilium[2].R[3,1,3]" valueReference="473" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="cilium[2].R[3,2,1]" valueReference="474" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="cilium[2].R[3,2,2]" valueReference="475" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="cilium[2].R[3,2,3]" valueReference="476" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="cilium[2].R[3,3,1]" valueReference="477" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="cilium[2].R[3,3,2]" valueReference="478" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="cilium[2].R[3,3,3]" valueReference="479" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="cilium[2].R[4,1,1]" valueReference="480" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="cilium[2].R[4,1,2]" valueReference="481" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="cilium[2].R[4,1,3]" valueReference="482" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="cilium[2].R[4,2,1]" valueReference="483" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="cilium[2].R[4,2,2]" valueReference="484" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="cilium[2].R[4,2,3]" valueReference="485" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="cilium[2].R[4,3,1]" valueReference="486" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="cilium[2].R[4,3,2]" valueReference="487" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="cilium[2].R[4,3,3]" valueReference="488" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="cilium[2].R[5,1,1]" valueReference="489" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="cilium[2].R[5,1,2]" valueReference="490" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="cilium[2].R[5,1,3]" valueReference="491" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="cilium[2].R[5,2,1]" valueReference="492" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="cilium[2].R[5,2,2]" valueReference="493" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="cilium[2].R[5,2,3]" valueReference="494" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="cilium[2].R[5,3,1]" valueReference="495" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="cilium[2].R[5,3,2]" valueReference="496" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="cilium[2].R[5,3,3]" valueReference="497" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="cilium[2].R[6,1,1]" valueReference="498" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="cilium[2].R[6,1,2]" valueReference="499" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="cilium[2].R[6,1,3]" valueReference="500" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="cilium[2].R[6,2,1]" valueReference="501" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="cilium[2].R[6,2,2]" valueReference="502" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="cilium[2].R[6,2,3]" valueReference="503" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="cilium[2].R[6,3,1]" valueReference="504" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="cilium[2].R[6,3,2]" valueReference="505" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="cilium[2].R[6,3,3]" valueReference="506" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="cilium[2].R[7,1,1]" valueReference="507" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="cilium[2].R[7,1,2]" valueReference="508" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="cilium[2].R[7,1,3]" valueReference="509" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="cilium[2].R[7,2,1]" valueReference="510" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="cilium[2].R[7,2,2]" valueReference="511" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="cilium[2].R[7,2,3]" valueReference="512" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="cilium[2].R[7,3,1]" valueReference="513" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="cilium[2].R[7,3,2]" valueReference="514" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="cilium[2].R[7,3,3]" valueReference="515" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="cilium[2].R[8,1,1]" valueReference="516" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="cilium[2].R[8,1,2]" valueReference="517" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="cilium[2].R[8,1,3]" valueReference="518" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="cilium[2].R[8,2,1]" valueReference="519" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="cilium[2].R[8,2,2]" valueReference="520" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="cilium[2].R[8,2,3]" valueReference="521" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="cilium[2].R[8,3,1]" valueReference="522" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="cilium[2].R[8,3,2]" valueReference="523" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="cilium[2].R[8,3,3]" valueReference="524" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="cilium[2].R[9,1,1]" valueReference="525" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="cilium[2].R[9,1,2]" valueReference="526" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="cilium[2].R[9,1,3]" valueReference="527" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="cilium[2].R[9,2,1]" valueReference="528" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="cilium[2].R[9,2,2]" valueReference="529" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="cilium[2].R[9,2,3]" valueReference="530" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="cilium[2].R[9,3,1]" valueReference="531" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="cilium[2].R[9,3,2]" valueReference="532" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="cilium[2].R[9,3,3]" valueReference="533" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="cilium[2].R[10,1,1]" valueReference="534" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="cilium[2].R[10,1,2]" valueReference="535" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="cilium[2].R[10,1,3]" valueReference="536" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="cilium[2].R[10,2,1]" valueReference="537" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="cilium[2].R[10,2,2]" valueReference="538" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="cilium[2].R[10,2,3]" valueReference="539" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="cilium[2].R[10,3,1]" valueReference="540" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="cilium[2].R[10,3,2]" valueReference="541" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="cilium[2].R[10,3,3]" valueReference="542" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="cilium[2].R[11,1,1]" valueReference="543" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="cilium[2].R[11,1,2]" valueReference="544" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="cilium[2].R[11,1,3]" valueReference="545" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="cilium[2].R[11,2,1]" valueReference="546" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="cilium[2].R[11,2,2]" valueReference="547" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="cilium[2].R[11,2,3]" valueReference="548" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="cilium[2].R[11,3,1]" valueReference="549" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="cilium[2].R[11,3,2]" valueReference="550" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="cilium[2].R[11,3,3]" valueReference="551" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="cilium[2].R[12,1,1]" valueReference="552" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="cilium[2].R[12,1,2]" valueReference="553" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="cilium[2].R[12,1,3]" valueReference="554" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="cilium[2].R[12,2,1]" valueReference="555" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="cilium[2].R[12,2,2]" valueReference="556" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="cilium[2].R[12,2,3]" valueReference="557" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="cilium[2].R[12,3,1]" valueReference="558" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="cilium[2].R[12,3,2]" valueReference="559" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="cilium[2].R[12,3,3]" valueReference="560" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="cilium[2].R[13,1,1]" valueReference="561" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="cilium[2].R[13,1,2]" valueReference="562" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="cilium[2].R[13,1,3]" valueReference="563" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="cilium[2].R[13,2,1]" valueReference="564" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="cilium[2].R[13,2,2]" valueReference="565" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="cilium[2].R[13,2,3]" valueReference="566" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="cilium[2].R[13,3,1]" valueReference="567" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="cilium[2].R[13,3,2]" valueReference="568" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="cilium[2].R[13,3,3]" valueReference="569" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="cilium[2].R[14,1,1]" valueReference="570" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="cilium[2].R[14,1,2]" valueReference="571" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="cilium[2].R[14,1,3]" valueReference="572" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="cilium[2].R[14,2,1]" valueReference="573" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="cilium[2].R[14,2,2]" valueReference="574" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="cilium[2].R[14,2,3]" valueReference="575" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="cilium[2].R[14,3,1]" valueReference="576" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="cilium[2].R[14,3,2]" valueReference="577" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="cilium[2].R[14,3,3]" valueReference="578" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="cilium[2].R[15,1,1]" valueReference="579" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="cilium[2].R[15,1,2]" valueReference="580" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="cilium[2].R[15,1,3]" valueReference="581" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="cilium[2].R[15,2,1]" valueReference="582" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="cilium[2].R[15,2,2]" valueReference="583" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="cilium[2].R[15,2,3]" valueReference="584" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="cilium[2].R[15,3,1]" valueReference="585" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="cilium[2].R[15,3,2]" valueReference="586" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="cilium[2].R[15,3,3]" valueReference="587" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="cilium[2].R[16,1,1]" valueReference="588" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="cilium[2].R[16,1,2]" valueReference="589" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="cilium[2].R[16,1,3]" valueReference="590" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="cilium[2].R[16,2,1]" valueReference="591" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="cilium[2].R[16,2,2]" valueReference="592" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="cilium[2].R[16,2,3]" valueReference="593" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="cilium[2].R[16,3,1]" valueReference="594" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="cilium[2].R[16,3,2]" valueReference="595" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="cilium[2].R[16,3,3]" valueReference="596" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="cilium[2].R[17,1,1]" valueReference="597" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="cilium[2].R[17,1,2]" valueReference="598" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="cilium[2].R[17,1,3]" valueReference="599" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="cilium[2].R[17,2,1]" valueReference="600" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="cilium[2].R[17,2,2]" valueReference="601" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="cilium[2].R[17,2,3]" valueReference="602" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="cilium[2].R[17,3,1]" valueReference="603" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="cilium[2].R[17,3,2]" valueReference="604" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="cilium[2].R[17,3,3]" valueReference="605" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="cilium[2].R[18,1,1]" valueReference="606" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="cilium[2].R[18,1,2]" valueReference="607" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="cilium[2].R[18,1,3]" valueReference="608" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="cilium[2].R[18,2,1]" valueReference="609" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="cilium[2].R[18,2,2]" valueReference="610" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="cilium[2].R[18,2,3]" valueReference="611" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="cilium[2].R[18,3,1]" valueReference="612" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="cilium[2].R[18,3,2]" valueReference="613" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="cilium[2].R[18,3,3]" valueReference="614" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="cilium[2].R[19,1,1]" valueReference="615" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="cilium[2].R[19,1,2]" valueReference="616" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="cilium[2].R[19,1,3]" valueReference="617" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="cilium[2].R[19,2,1]" valueReference="618" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="cilium[2].R[19,2,2]" valueReference="619" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="cilium[2].R[19,2,3]" valueReference="620" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="cilium[2].R[19,3,1]" valueReference="621" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="cilium[2].R[19,3,2]" valueReference="622" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="cilium[2].R[19,3,3]" valueReference="623" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="cilium[2].R[20,1,1]" valueReference="624" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="cilium[2].R[20,1,2]" valueReference="625" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="cilium[2].R[20,1,3]" valueReference="626" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="cilium[2].R[20,2,1]" valueReference="627" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="cilium[2].R[20,2,2]" valueReference="628" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="cilium[2].R[20,2,3]" valueReference="629" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="cilium[2].R[20,3,1]" valueReference="630" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="cilium[2].R[20,3,2]" valueReference="631" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="cilium[2].R[20,3,3]" valueReference="632" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="cilium[2].R[21,1,1]" valueReference="633" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="cilium[2].R[21,1,2]" valueReference="634" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="cilium[2].R[21,1,3]" valueReference="635" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="cilium[2].R[21,2,1]" valueReference="636" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="cilium[2].R[21,2,2]" valueReference="637" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="cilium[2].R[21,2,3]" valueReference="638" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="cilium[2].R[21,3,1]" valueReference="639" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="cilium[2].R[21,3,2]" valueReference="640" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="cilium[2].R[21,3,3]" valueReference="641" description="Resistance tensor of the node, R = -dF/dv of cilium 2" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="cilium[2].r[1,1]" valueReference="642" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="cilium[2].r[1,2]" valueReference="643" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="cilium[2].r[1,3]" valueReference="644" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="cilium[2].r[2,1]" valueReference="645" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="cilium[2].r[2,2]" valueReference="646" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="cilium[2].r[2,3]" valueReference="647" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="cilium[2].r[3,1]" valueReference="648" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="cilium[2].r[3,2]" valueReference="649" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="cilium[2].r[3,3]" valueReference="650" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="cilium[2].r[4,1]" valueReference="651" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="cilium[2].r[4,2]" valueReference="652" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="cilium[2].r[4,3]" valueReference="653" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="cilium[2].r[5,1]" valueReference="654" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="cilium[2].r[5,2]" valueReference="655" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="cilium[2].r[5,3]" valueReference="656" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="cilium[2].r[6,1]" valueReference="657" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="cilium[2].r[6,2]" valueReference="658" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="cilium[2].r[6,3]" valueReference="659" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="cilium[2].r[7,1]" valueReference="660" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="cilium[2].r[7,2]" valueReference="661" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="cilium[2].r[7,3]" valueReference="662" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="cilium[2].r[8,1]" valueReference="663" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="cilium[2].r[8,2]" valueReference="664" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="cilium[2].r[8,3]" valueReference="665" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="cilium[2].r[9,1]" valueReference="666" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="cilium[2].r[9,2]" valueReference="667" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="cilium[2].r[9,3]" valueReference="668" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="cilium[2].r[10,1]" valueReference="669" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="cilium[2].r[10,2]" valueReference="670" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="cilium[2].r[10,3]" valueReference="671" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="cilium[2].r[11,1]" valueReference="672" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="cilium[2].r[11,2]" valueReference="673" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="cilium[2].r[11,3]" valueReference="674" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="cilium[2].r[12,1]" valueReference="675" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="cilium[2].r[12,2]" valueReference="676" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="cilium[2].r[12,3]" valueReference="677" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="cilium[2].r[13,1]" valueReference="678" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="cilium[2].r[13,2]" valueReference="679" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="cilium[2].r[13,3]" valueReference="680" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="cilium[2].r[14,1]" valueReference="681" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="cilium[2].r[14,2]" valueReference="682" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="cilium[2].r[14,3]" valueReference="683" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="cilium[2].r[15,1]" valueReference="684" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="cilium[2].r[15,2]" valueReference="685" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="cilium[2].r[15,3]" valueReference="686" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="cilium[2].r[16,1]" valueReference="687" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="cilium[2].r[16,2]" valueReference="688" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="cilium[2].r[16,3]" valueReference="689" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="cilium[2].r[17,1]" valueReference="690" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="cilium[2].r[17,2]" valueReference="691" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="cilium[2].r[17,3]" valueReference="692" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="cilium[2].r[18,1]" valueReference="693" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="cilium[2].r[18,2]" valueReference="694" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="cilium[2].r[18,3]" valueReference="695" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="cilium[2].r[19,1]" valueReference="696" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="cilium[2].r[19,2]" valueReference="697" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="cilium[2].r[19,3]" valueReference="698" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="cilium[2].r[20,1]" valueReference="699" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="cilium[2].r[20,2]" valueReference="700" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="cilium[2].r[20,3]" valueReference="701" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="cilium[2].r[21,1]" valueReference="702" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="cilium[2].r[21,2]" valueReference="703" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="cilium[2].r[21,3]" valueReference="704" description="Node position of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="cilium[2].v[1,1]" valueReference="705" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="cilium[2].v[1,2]" valueReference="706" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="cilium[2].v[1,3]" valueReference="707" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="cilium[2].v[2,1]" valueReference="708" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="cilium[2].v[2,2]" valueReference="709" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="cilium[2].v[2,3]" valueReference="710" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="cilium[2].v[3,1]" valueReference="711" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="cilium[2].v[3,2]" valueReference="712" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="cilium[2].v[3,3]" valueReference="713" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="cilium[2].v[4,1]" valueReference="714" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="cilium[2].v[4,2]" valueReference="715" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="cilium[2].v[4,3]" valueReference="716" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="cilium[2].v[5,1]" valueReference="717" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="cilium[2].v[5,2]" valueReference="718" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="cilium[2].v[5,3]" valueReference="719" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="cilium[2].v[6,1]" valueReference="720" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="cilium[2].v[6,2]" valueReference="721" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="cilium[2].v[6,3]" valueReference="722" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="cilium[2].v[7,1]" valueReference="723" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="cilium[2].v[7,2]" valueReference="724" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="cilium[2].v[7,3]" valueReference="725" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="cilium[2].v[8,1]" valueReference="726" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="cilium[2].v[8,2]" valueReference="727" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="cilium[2].v[8,3]" valueReference="728" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="cilium[2].v[9,1]" valueReference="729" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="cilium[2].v[9,2]" valueReference="730" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="cilium[2].v[9,3]" valueReference="731" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="cilium[2].v[10,1]" valueReference="732" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="cilium[2].v[10,2]" valueReference="733" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="cilium[2].v[10,3]" valueReference="734" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="cilium[2].v[11,1]" valueReference="735" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="cilium[2].v[11,2]" valueReference="736" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="cilium[2].v[11,3]" valueReference="737" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="cilium[2].v[12,1]" valueReference="738" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="cilium[2].v[12,2]" valueReference="739" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="cilium[2].v[12,3]" valueReference="740" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="cilium[2].v[13,1]" valueReference="741" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="cilium[2].v[13,2]" valueReference="742" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="cilium[2].v[13,3]" valueReference="743" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="cilium[2].v[14,1]" valueReference="744" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="cilium[2].v[14,2]" valueReference="745" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="cilium[2].v[14,3]" valueReference="746" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="cilium[2].v[15,1]" valueReference="747" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="cilium[2].v[15,2]" valueReference="748" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="cilium[2].v[15,3]" valueReference="749" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="cilium[2].v[16,1]" valueReference="750" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="cilium[2].v[16,2]" valueReference="751" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="cilium[2].v[16,3]" valueReference="752" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="cilium[2].v[17,1]" valueReference="753" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="cilium[2].v[17,2]" valueReference="754" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="cilium[2].v[17,3]" valueReference="755" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="cilium[2].v[18,1]" valueReference="756" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="cilium[2].v[18,2]" valueReference="757" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="cilium[2].v[18,3]" valueReference="758" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="cilium[2].v[19,1]" valueReference="759" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="cilium[2].v[19,2]" valueReference="760" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="cilium[2].v[19,3]" valueReference="761" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="cilium[2].v[20,1]" valueReference="762" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="cilium[2].v[20,2]" valueReference="763" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="cilium[2].v[20,3]" valueReference="764" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="cilium[2].v[21,1]" valueReference="765" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="cilium[2].v[21,2]" valueReference="766" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="cilium[2].v[21,3]" valueReference="767" description="Node velocity of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="cilium[2].phase" valueReference="768" description="Beat phase omega t - phi, unwrapped of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="cilium[2].power" valueReference="769" description="Mechanical power of the active forcing of cilium 2" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="cilium[3].base[1]" valueReference="770" description="Base position on the epithelium (x = 0) of cilium 3" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="cilium[3].base[2]" valueReference="771" description="Base position on the epithelium (x = 0) of cilium 3" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="4e-6"/></ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="cilium[3].base[3]" valueReference="772" description="Base position on the epithelium (x = 0) of cilium 3" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="cilium[3].phi" valueReference="773" description="Phase phi of the active forcing, eq. (12) of cilium 3" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="1.5707963267948966"/></ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="cilium[3].theta0" valueReference="774" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 3" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="cilium[3].Frest[1,1]" valueReference="775" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="cilium[3].Frest[1,2]" valueReference="776" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="cilium[3].Frest[1,3]" valueReference="777" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="cilium[3].Frest[2,1]" valueReference="778" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="cilium[3].Frest[2,2]" valueReference="779" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="cilium[3].Frest[2,3]" valueReference="780" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="cilium[3].Frest[3,1]" valueReference="781" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="cilium[3].Frest[3,2]" valueReference="782" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="cilium[3].Frest[3,3]" valueReference="783" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="cilium[3].Frest[4,1]" valueReference="784" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="cilium[3].Frest[4,2]" valueReference="785" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="cilium[3].Frest[4,3]" valueReference="786" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="cilium[3].Frest[5,1]" valueReference="787" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="cilium[3].Frest[5,2]" valueReference="788" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="cilium[3].Frest[5,3]" valueReference="789" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="cilium[3].Frest[6,1]" valueReference="790" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="cilium[3].Frest[6,2]" valueReference="791" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="cilium[3].Frest[6,3]" valueReference="792" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="cilium[3].Frest[7,1]" valueReference="793" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="cilium[3].Frest[7,2]" valueReference="794" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="cilium[3].Frest[7,3]" valueReference="795" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="cilium[3].Frest[8,1]" valueReference="796" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="cilium[3].Frest[8,2]" valueReference="797" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="cilium[3].Frest[8,3]" valueReference="798" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="cilium[3].Frest[9,1]" valueReference="799" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="cilium[3].Frest[9,2]" valueReference="800" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="cilium[3].Frest[9,3]" valueReference="801" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="cilium[3].Frest[10,1]" valueReference="802" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="cilium[3].Frest[10,2]" valueReference="803" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="cilium[3].Frest[10,3]" valueReference="804" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="cilium[3].Frest[11,1]" valueReference="805" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="cilium[3].Frest[11,2]" valueReference="806" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="cilium[3].Frest[11,3]" valueReference="807" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="cilium[3].Frest[12,1]" valueReference="808" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="cilium[3].Frest[12,2]" valueReference="809" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="cilium[3].Frest[12,3]" valueReference="810" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="cilium[3].Frest[13,1]" valueReference="811" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="cilium[3].Frest[13,2]" valueReference="812" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="cilium[3].Frest[13,3]" valueReference="813" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="cilium[3].Frest[14,1]" valueReference="814" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="cilium[3].Frest[14,2]" valueReference="815" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="cilium[3].Frest[14,3]" valueReference="816" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="cilium[3].Frest[15,1]" valueReference="817" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="cilium[3].Frest[15,2]" valueReference="818" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="cilium[3].Frest[15,3]" valueReference="819" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="cilium[3].Frest[16,1]" valueReference="820" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="cilium[3].Frest[16,2]" valueReference="821" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="cilium[3].Frest[16,3]" valueReference="822" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="cilium[3].Frest[17,1]" valueReference="823" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="cilium[3].Frest[17,2]" valueReference="824" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="cilium[3].Frest[17,3]" valueReference="825" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="cilium[3].Frest[18,1]" valueReference="826" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="cilium[3].Frest[18,2]" valueReference="827" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="cilium[3].Frest[18,3]" valueReference="828" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="cilium[3].Frest[19,1]" valueReference="829" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="cilium[3].Frest[19,2]" valueReference="830" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="cilium[3].Frest[19,3]" valueReference="831" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="cilium[3].Frest[20,1]" valueReference="832" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="cilium[3].Frest[20,2]" valueReference="833" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="cilium[3].Frest[20,3]" valueReference="834" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="cilium[3].Frest[21,1]" valueReference="835" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="cilium[3].Frest[21,2]" valueReference="836" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="cilium[3].Frest[21,3]" valueReference="837" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 3" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="cilium[3].R[1,1,1]" valueReference="838" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="cilium[3].R[1,1,2]" valueReference="839" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="cilium[3].R[1,1,3]" valueReference="840" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="cilium[3].R[1,2,1]" valueReference="841" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="cilium[3].R[1,2,2]" valueReference="842" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="cilium[3].R[1,2,3]" valueReference="843" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="cilium[3].R[1,3,1]" valueReference="844" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="cilium[3].R[1,3,2]" valueReference="845" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="cilium[3].R[1,3,3]" valueReference="846" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="cilium[3].R[2,1,1]" valueReference="847" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="cilium[3].R[2,1,2]" valueReference="848" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="cilium[3].R[2,1,3]" valueReference="849" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="cilium[3].R[2,2,1]" valueReference="850" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="cilium[3].R[2,2,2]" valueReference="851" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="cilium[3].R[2,2,3]" valueReference="852" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="cilium[3].R[2,3,1]" valueReference="853" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="cilium[3].R[2,3,2]" valueReference="854" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="cilium[3].R[2,3,3]" valueReference="855" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="cilium[3].R[3,1,1]" valueReference="856" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="cilium[3].R[3,1,2]" valueReference="857" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="cilium[3].R[3,1,3]" valueReference="858" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="cilium[3].R[3,2,1]" valueReference="859" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="cilium[3].R[3,2,2]" valueReference="860" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="cilium[3].R[3,2,3]" valueReference="861" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="cilium[3].R[3,3,1]" valueReference="862" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="cilium[3].R[3,3,2]" valueReference="863" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="cilium[3].R[3,3,3]" valueReference="864" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="cilium[3].R[4,1,1]" valueReference="865" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="cilium[3].R[4,1,2]" valueReference="866" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="cilium[3].R[4,1,3]" valueReference="867" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="cilium[3].R[4,2,1]" valueReference="868" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="cilium[3].R[4,2,2]" valueReference="869" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="cilium[3].R[4,2,3]" valueReference="870" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="cilium[3].R[4,3,1]" valueReference="871" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="cilium[3].R[4,3,2]" valueReference="872" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="cilium[3].R[4,3,3]" valueReference="873" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="cilium[3].R[5,1,1]" valueReference="874" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="cilium[3].R[5,1,2]" valueReference="875" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="cilium[3].R[5,1,3]" valueReference="876" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="cilium[3].R[5,2,1]" valueReference="877" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="cilium[3].R[5,2,2]" valueReference="878" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="cilium[3].R[5,2,3]" valueReference="879" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="cilium[3].R[5,3,1]" valueReference="880" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="cilium[3].R[5,3,2]" valueReference="881" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="cilium[3].R[5,3,3]" valueReference="882" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="cilium[3].R[6,1,1]" valueReference="883" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="cilium[3].R[6,1,2]" valueReference="884" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="cilium[3].R[6,1,3]" valueReference="885" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="cilium[3].R[6,2,1]" valueReference="886" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="cilium[3].R[6,2,2]" valueReference="887" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="cilium[3].R[6,2,3]" valueReference="888" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="cilium[3].R[6,3,1]" valueReference="889" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="cilium[3].R[6,3,2]" valueReference="890" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="cilium[3].R[6,3,3]" valueReference="891" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="cilium[3].R[7,1,1]" valueReference="892" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="cilium[3].R[7,1,2]" valueReference="893" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="cilium[3].R[7,1,3]" valueReference="894" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="cilium[3].R[7,2,1]" valueReference="895" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="cilium[3].R[7,2,2]" valueReference="896" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="cilium[3].R[7,2,3]" valueReference="897" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="cilium[3].R[7,3,1]" valueReference="898" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="cilium[3].R[7,3,2]" valueReference="899" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="cilium[3].R[7,3,3]" valueReference="900" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="cilium[3].R[8,1,1]" valueReference="901" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="cilium[3].R[8,1,2]" valueReference="902" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="cilium[3].R[8,1,3]" valueReference="903" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="cilium[3].R[8,2,1]" valueReference="904" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="cilium[3].R[8,2,2]" valueReference="905" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="cilium[3].R[8,2,3]" valueReference="906" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="cilium[3].R[8,3,1]" valueReference="907" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="cilium[3].R[8,3,2]" valueReference="908" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="cilium[3].R[8,3,3]" valueReference="909" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="cilium[3].R[9,1,1]" valueReference="910" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="cilium[3].R[9,1,2]" valueReference="911" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="cilium[3].R[9,1,3]" valueReference="912" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="cilium[3].R[9,2,1]" valueReference="913" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="cilium[3].R[9,2,2]" valueReference="914" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="cilium[3].R[9,2,3]" valueReference="915" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="cilium[3].R[9,3,1]" valueReference="916" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="cilium[3].R[9,3,2]" valueReference="917" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="cilium[3].R[9,3,3]" valueReference="918" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="cilium[3].R[10,1,1]" valueReference="919" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="cilium[3].R[10,1,2]" valueReference="920" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="cilium[3].R[10,1,3]" valueReference="921" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="cilium[3].R[10,2,1]" valueReference="922" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="cilium[3].R[10,2,2]" valueReference="923" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="cilium[3].R[10,2,3]" valueReference="924" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="cilium[3].R[10,3,1]" valueReference="925" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="cilium[3].R[10,3,2]" valueReference="926" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="cilium[3].R[10,3,3]" valueReference="927" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="cilium[3].R[11,1,1]" valueReference="928" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="cilium[3].R[11,1,2]" valueReference="929" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="cilium[3].R[11,1,3]" valueReference="930" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="cilium[3].R[11,2,1]" valueReference="931" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="cilium[3].R[11,2,2]" valueReference="932" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="cilium[3].R[11,2,3]" valueReference="933" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="cilium[3].R[11,3,1]" valueReference="934" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="cilium[3].R[11,3,2]" valueReference="935" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="cilium[3].R[11,3,3]" valueReference="936" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="cilium[3].R[12,1,1]" valueReference="937" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="cilium[3].R[12,1,2]" valueReference="938" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="cilium[3].R[12,1,3]" valueReference="939" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="cilium[3].R[12,2,1]" valueReference="940" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="cilium[3].R[12,2,2]" valueReference="941" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="cilium[3].R[12,2,3]" valueReference="942" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="cilium[3].R[12,3,1]" valueReference="943" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="cilium[3].R[12,3,2]" valueReference="944" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="cilium[3].R[12,3,3]" valueReference="945" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="cilium[3].R[13,1,1]" valueReference="946" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="cilium[3].R[13,1,2]" valueReference="947" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="cilium[3].R[13,1,3]" valueReference="948" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="cilium[3].R[13,2,1]" valueReference="949" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="cilium[3].R[13,2,2]" valueReference="950" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="cilium[3].R[13,2,3]" valueReference="951" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="cilium[3].R[13,3,1]" valueReference="952" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="cilium[3].R[13,3,2]" valueReference="953" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="cilium[3].R[13,3,3]" valueReference="954" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="cilium[3].R[14,1,1]" valueReference="955" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="cilium[3].R[14,1,2]" valueReference="956" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="cilium[3].R[14,1,3]" valueReference="957" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="cilium[3].R[14,2,1]" valueReference="958" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="cilium[3].R[14,2,2]" valueReference="959" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="cilium[3].R[14,2,3]" valueReference="960" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="cilium[3].R[14,3,1]" valueReference="961" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="cilium[3].R[14,3,2]" valueReference="962" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="cilium[3].R[14,3,3]" valueReference="963" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="cilium[3].R[15,1,1]" valueReference="964" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="cilium[3].R[15,1,2]" valueReference="965" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="cilium[3].R[15,1,3]" valueReference="966" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="cilium[3].R[15,2,1]" valueReference="967" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="cilium[3].R[15,2,2]" valueReference="968" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="cilium[3].R[15,2,3]" valueReference="969" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="cilium[3].R[15,3,1]" valueReference="970" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="cilium[3].R[15,3,2]" valueReference="971" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="cilium[3].R[15,3,3]" valueReference="972" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="cilium[3].R[16,1,1]" valueReference="973" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="cilium[3].R[16,1,2]" valueReference="974" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="cilium[3].R[16,1,3]" valueReference="975" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="cilium[3].R[16,2,1]" valueReference="976" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="cilium[3].R[16,2,2]" valueReference="977" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="cilium[3].R[16,2,3]" valueReference="978" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="cilium[3].R[16,3,1]" valueReference="979" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="cilium[3].R[16,3,2]" valueReference="980" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="cilium[3].R[16,3,3]" valueReference="981" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="cilium[3].R[17,1,1]" valueReference="982" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="cilium[3].R[17,1,2]" valueReference="983" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="cilium[3].R[17,1,3]" valueReference="984" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="cilium[3].R[17,2,1]" valueReference="985" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="cilium[3].R[17,2,2]" valueReference="986" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="cilium[3].R[17,2,3]" valueReference="987" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="cilium[3].R[17,3,1]" valueReference="988" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="cilium[3].R[17,3,2]" valueReference="989" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="cilium[3].R[17,3,3]" valueReference="990" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="cilium[3].R[18,1,1]" valueReference="991" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="cilium[3].R[18,1,2]" valueReference="992" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="cilium[3].R[18,1,3]" valueReference="993" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="cilium[3].R[18,2,1]" valueReference="994" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="cilium[3].R[18,2,2]" valueReference="995" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="cilium[3].R[18,2,3]" valueReference="996" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="cilium[3].R[18,3,1]" valueReference="997" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="cilium[3].R[18,3,2]" valueReference="998" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="cilium[3].R[18,3,3]" valueReference="999" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="cilium[3].R[19,1,1]" valueReference="1000" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="cilium[3].R[19,1,2]" valueReference="1001" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="cilium[3].R[19,1,3]" valueReference="1002" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="cilium[3].R[19,2,1]" valueReference="1003" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="cilium[3].R[19,2,2]" valueReference="1004" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="cilium[3].R[19,2,3]" valueReference="1005" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="cilium[3].R[19,3,1]" valueReference="1006" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="cilium[3].R[19,3,2]" valueReference="1007" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="cilium[3].R[19,3,3]" valueReference="1008" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="cilium[3].R[20,1,1]" valueReference="1009" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="cilium[3].R[20,1,2]" valueReference="1010" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="cilium[3].R[20,1,3]" valueReference="1011" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="cilium[3].R[20,2,1]" valueReference="1012" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="cilium[3].R[20,2,2]" valueReference="1013" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="cilium[3].R[20,2,3]" valueReference="1014" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="cilium[3].R[20,3,1]" valueReference="1015" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="cilium[3].R[20,3,2]" valueReference="1016" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="cilium[3].R[20,3,3]" valueReference="1017" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="cilium[3].R[21,1,1]" valueReference="1018" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="cilium[3].R[21,1,2]" valueReference="1019" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="cilium[3].R[21,1,3]" valueReference="1020" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="cilium[3].R[21,2,1]" valueReference="1021" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="cilium[3].R[21,2,2]" valueReference="1022" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="cilium[3].R[21,2,3]" valueReference="1023" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="cilium[3].R[21,3,1]" valueReference="1024" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="cilium[3].R[21,3,2]" valueReference="1025" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="cilium[3].R[21,3,3]" valueReference="1026" description="Resistance tensor of the node, R = -dF/dv of cilium 3" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="cilium[3].r[1,1]" valueReference="1027" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="cilium[3].r[1,2]" valueReference="1028" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="cilium[3].r[1,3]" valueReference="1029" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="cilium[3].r[2,1]" valueReference="1030" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="cilium[3].r[2,2]" valueReference="1031" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="cilium[3].r[2,3]" valueReference="1032" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="cilium[3].r[3,1]" valueReference="1033" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="cilium[3].r[3,2]" valueReference="1034" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="cilium[3].r[3,3]" valueReference="1035" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="cilium[3].r[4,1]" valueReference="1036" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="cilium[3].r[4,2]" valueReference="1037" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="cilium[3].r[4,3]" valueReference="1038" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="cilium[3].r[5,1]" valueReference="1039" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="cilium[3].r[5,2]" valueReference="1040" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="cilium[3].r[5,3]" valueReference="1041" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="cilium[3].r[6,1]" valueReference="1042" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="cilium[3].r[6,2]" valueReference="1043" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="cilium[3].r[6,3]" valueReference="1044" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="cilium[3].r[7,1]" valueReference="1045" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="cilium[3].r[7,2]" valueReference="1046" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="cilium[3].r[7,3]" valueReference="1047" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="cilium[3].r[8,1]" valueReference="1048" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="cilium[3].r[8,2]" valueReference="1049" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="cilium[3].r[8,3]" valueReference="1050" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="cilium[3].r[9,1]" valueReference="1051" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="cilium[3].r[9,2]" valueReference="1052" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="cilium[3].r[9,3]" valueReference="1053" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="cilium[3].r[10,1]" valueReference="1054" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="cilium[3].r[10,2]" valueReference="1055" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="cilium[3].r[10,3]" valueReference="1056" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="cilium[3].r[11,1]" valueReference="1057" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="cilium[3].r[11,2]" valueReference="1058" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="cilium[3].r[11,3]" valueReference="1059" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="cilium[3].r[12,1]" valueReference="1060" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="cilium[3].r[12,2]" valueReference="1061" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="cilium[3].r[12,3]" valueReference="1062" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="cilium[3].r[13,1]" valueReference="1063" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="cilium[3].r[13,2]" valueReference="1064" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="cilium[3].r[13,3]" valueReference="1065" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="cilium[3].r[14,1]" valueReference="1066" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="cilium[3].r[14,2]" valueReference="1067" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="cilium[3].r[14,3]" valueReference="1068" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="cilium[3].r[15,1]" valueReference="1069" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="cilium[3].r[15,2]" valueReference="1070" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="cilium[3].r[15,3]" valueReference="1071" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="cilium[3].r[16,1]" valueReference="1072" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="cilium[3].r[16,2]" valueReference="1073" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="cilium[3].r[16,3]" valueReference="1074" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="cilium[3].r[17,1]" valueReference="1075" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="cilium[3].r[17,2]" valueReference="1076" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="cilium[3].r[17,3]" valueReference="1077" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="cilium[3].r[18,1]" valueReference="1078" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="cilium[3].r[18,2]" valueReference="1079" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="cilium[3].r[18,3]" valueReference="1080" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="cilium[3].r[19,1]" valueReference="1081" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="cilium[3].r[19,2]" valueReference="1082" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="cilium[3].r[19,3]" valueReference="1083" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="cilium[3].r[20,1]" valueReference="1084" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="cilium[3].r[20,2]" valueReference="1085" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="cilium[3].r[20,3]" valueReference="1086" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="cilium[3].r[21,1]" valueReference="1087" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="cilium[3].r[21,2]" valueReference="1088" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="cilium[3].r[21,3]" valueReference="1089" description="Node position of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="cilium[3].v[1,1]" valueReference="1090" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="cilium[3].v[1,2]" valueReference="1091" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="cilium[3].v[1,3]" valueReference="1092" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="cilium[3].v[2,1]" valueReference="1093" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="cilium[3].v[2,2]" valueReference="1094" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="cilium[3].v[2,3]" valueReference="1095" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="cilium[3].v[3,1]" valueReference="1096" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="cilium[3].v[3,2]" valueReference="1097" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="cilium[3].v[3,3]" valueReference="1098" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1100 -->
    <ScalarVariable name="cilium[3].v[4,1]" valueReference="1099" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1101 -->
    <ScalarVariable name="cilium[3].v[4,2]" valueReference="1100" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1102 -->
    <ScalarVariable name="cilium[3].v[4,3]" valueReference="1101" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1103 -->
    <ScalarVariable name="cilium[3].v[5,1]" valueReference="1102" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1104 -->
    <ScalarVariable name="cilium[3].v[5,2]" valueReference="1103" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1105 -->
    <ScalarVariable name="cilium[3].v[5,3]" valueReference="1104" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1106 -->
    <ScalarVariable name="cilium[3].v[6,1]" valueReference="1105" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1107 -->
    <ScalarVariable name="cilium[3].v[6,2]" valueReference="1106" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1108 -->
    <ScalarVariable name="cilium[3].v[6,3]" valueReference="1107" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1109 -->
    <ScalarVariable name="cilium[3].v[7,1]" valueReference="1108" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1110 -->
    <ScalarVariable name="cilium[3].v[7,2]" valueReference="1109" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1111 -->
    <ScalarVariable name="cilium[3].v[7,3]" valueReference="1110" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1112 -->
    <ScalarVariable name="cilium[3].v[8,1]" valueReference="1111" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1113 -->
    <ScalarVariable name="cilium[3].v[8,2]" valueReference="1112" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1114 -->
    <ScalarVariable name="cilium[3].v[8,3]" valueReference="1113" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1115 -->
    <ScalarVariable name="cilium[3].v[9,1]" valueReference="1114" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1116 -->
    <ScalarVariable name="cilium[3].v[9,2]" valueReference="1115" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1117 -->
    <ScalarVariable name="cilium[3].v[9,3]" valueReference="1116" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1118 -->
    <ScalarVariable name="cilium[3].v[10,1]" valueReference="1117" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1119 -->
    <ScalarVariable name="cilium[3].v[10,2]" valueReference="1118" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1120 -->
    <ScalarVariable name="cilium[3].v[10,3]" valueReference="1119" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1121 -->
    <ScalarVariable name="cilium[3].v[11,1]" valueReference="1120" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1122 -->
    <ScalarVariable name="cilium[3].v[11,2]" valueReference="1121" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1123 -->
    <ScalarVariable name="cilium[3].v[11,3]" valueReference="1122" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1124 -->
    <ScalarVariable name="cilium[3].v[12,1]" valueReference="1123" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1125 -->
    <ScalarVariable name="cilium[3].v[12,2]" valueReference="1124" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1126 -->
    <ScalarVariable name="cilium[3].v[12,3]" valueReference="1125" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1127 -->
    <ScalarVariable name="cilium[3].v[13,1]" valueReference="1126" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1128 -->
    <ScalarVariable name="cilium[3].v[13,2]" valueReference="1127" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1129 -->
    <ScalarVariable name="cilium[3].v[13,3]" valueReference="1128" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1130 -->
    <ScalarVariable name="cilium[3].v[14,1]" valueReference="1129" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1131 -->
    <ScalarVariable name="cilium[3].v[14,2]" valueReference="1130" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1132 -->
    <ScalarVariable name="cilium[3].v[14,3]" valueReference="1131" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1133 -->
    <ScalarVariable name="cilium[3].v[15,1]" valueReference="1132" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1134 -->
    <ScalarVariable name="cilium[3].v[15,2]" valueReference="1133" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1135 -->
    <ScalarVariable name="cilium[3].v[15,3]" valueReference="1134" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1136 -->
    <ScalarVariable name="cilium[3].v[16,1]" valueReference="1135" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1137 -->
    <ScalarVariable name="cilium[3].v[16,2]" valueReference="1136" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1138 -->
    <ScalarVariable name="cilium[3].v[16,3]" valueReference="1137" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1139 -->
    <ScalarVariable name="cilium[3].v[17,1]" valueReference="1138" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1140 -->
    <ScalarVariable name="cilium[3].v[17,2]" valueReference="1139" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1141 -->
    <ScalarVariable name="cilium[3].v[17,3]" valueReference="1140" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1142 -->
    <ScalarVariable name="cilium[3].v[18,1]" valueReference="1141" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1143 -->
    <ScalarVariable name="cilium[3].v[18,2]" valueReference="1142" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1144 -->
    <ScalarVariable name="cilium[3].v[18,3]" valueReference="1143" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1145 -->
    <ScalarVariable name="cilium[3].v[19,1]" valueReference="1144" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1146 -->
    <ScalarVariable name="cilium[3].v[19,2]" valueReference="1145" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1147 -->
    <ScalarVariable name="cilium[3].v[19,3]" valueReference="1146" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1148 -->
    <ScalarVariable name="cilium[3].v[20,1]" valueReference="1147" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1149 -->
    <ScalarVariable name="cilium[3].v[20,2]" valueReference="1148" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1150 -->
    <ScalarVariable name="cilium[3].v[20,3]" valueReference="1149" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1151 -->
    <ScalarVariable name="cilium[3].v[21,1]" valueReference="1150" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1152 -->
    <ScalarVariable name="cilium[3].v[21,2]" valueReference="1151" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1153 -->
    <ScalarVariable name="cilium[3].v[21,3]" valueReference="1152" description="Node velocity of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1154 -->
    <ScalarVariable name="cilium[3].phase" valueReference="1153" description="Beat phase omega t - phi, unwrapped of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 1155 -->
    <ScalarVariable name="cilium[3].power" valueReference="1154" description="Mechanical power of the active forcing of cilium 3" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 1156 -->
    <ScalarVariable name="cilium[4].base[1]" valueReference="1155" description="Base position on the epithelium (x = 0) of cilium 4" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 1157 -->
    <ScalarVariable name="cilium[4].base[2]" valueReference="1156" description="Base position on the epithelium (x = 0) of cilium 4" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="6e-6"/></ScalarVariable>
    <!-- index 1158 -->
    <ScalarVariable name="cilium[4].base[3]" valueReference="1157" description="Base position on the epithelium (x = 0) of cilium 4" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 1159 -->
    <ScalarVariable name="cilium[4].phi" valueReference="1158" description="Phase phi of the active forcing, eq. (12) of cilium 4" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="2.356194490192345"/></ScalarVariable>
    <!-- index 1160 -->
    <ScalarVariable name="cilium[4].theta0" valueReference="1159" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 4" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 1161 -->
    <ScalarVariable name="cilium[4].Frest[1,1]" valueReference="1160" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1162 -->
    <ScalarVariable name="cilium[4].Frest[1,2]" valueReference="1161" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1163 -->
    <ScalarVariable name="cilium[4].Frest[1,3]" valueReference="1162" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1164 -->
    <ScalarVariable name="cilium[4].Frest[2,1]" valueReference="1163" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1165 -->
    <ScalarVariable name="cilium[4].Frest[2,2]" valueReference="1164" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1166 -->
    <ScalarVariable name="cilium[4].Frest[2,3]" valueReference="1165" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1167 -->
    <ScalarVariable name="cilium[4].Frest[3,1]" valueReference="1166" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1168 -->
    <ScalarVariable name="cilium[4].Frest[3,2]" valueReference="1167" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1169 -->
    <ScalarVariable name="cilium[4].Frest[3,3]" valueReference="1168" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1170 -->
    <ScalarVariable name="cilium[4].Frest[4,1]" valueReference="1169" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1171 -->
    <ScalarVariable name="cilium[4].Frest[4,2]" valueReference="1170" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1172 -->
    <ScalarVariable name="cilium[4].Frest[4,3]" valueReference="1171" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1173 -->
    <ScalarVariable name="cilium[4].Frest[5,1]" valueReference="1172" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1174 -->
    <ScalarVariable name="cilium[4].Frest[5,2]" valueReference="1173" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1175 -->
    <ScalarVariable name="cilium[4].Frest[5,3]" valueReference="1174" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1176 -->
    <ScalarVariable name="cilium[4].Frest[6,1]" valueReference="1175" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1177 -->
    <ScalarVariable name="cilium[4].Frest[6,2]" valueReference="1176" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1178 -->
    <ScalarVariable name="cilium[4].Frest[6,3]" valueReference="1177" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1179 -->
    <ScalarVariable name="cilium[4].Frest[7,1]" valueReference="1178" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1180 -->
    <ScalarVariable name="cilium[4].Frest[7,2]" valueReference="1179" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1181 -->
    <ScalarVariable name="cilium[4].Frest[7,3]" valueReference="1180" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1182 -->
    <ScalarVariable name="cilium[4].Frest[8,1]" valueReference="1181" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1183 -->
    <ScalarVariable name="cilium[4].Frest[8,2]" valueReference="1182" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1184 -->
    <ScalarVariable name="cilium[4].Frest[8,3]" valueReference="1183" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1185 -->
    <ScalarVariable name="cilium[4].Frest[9,1]" valueReference="1184" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1186 -->
    <ScalarVariable name="cilium[4].Frest[9,2]" valueReference="1185" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1187 -->
    <ScalarVariable name="cilium[4].Frest[9,3]" valueReference="1186" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1188 -->
    <ScalarVariable name="cilium[4].Frest[10,1]" valueReference="1187" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1189 -->
    <ScalarVariable name="cilium[4].Frest[10,2]" valueReference="1188" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1190 -->
    <ScalarVariable name="cilium[4].Frest[10,3]" valueReference="1189" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1191 -->
    <ScalarVariable name="cilium[4].Frest[11,1]" valueReference="1190" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1192 -->
    <ScalarVariable name="cilium[4].Frest[11,2]" valueReference="1191" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1193 -->
    <ScalarVariable name="cilium[4].Frest[11,3]" valueReference="1192" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1194 -->
    <ScalarVariable name="cilium[4].Frest[12,1]" valueReference="1193" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1195 -->
    <ScalarVariable name="cilium[4].Frest[12,2]" valueReference="1194" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1196 -->
    <ScalarVariable name="cilium[4].Frest[12,3]" valueReference="1195" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1197 -->
    <ScalarVariable name="cilium[4].Frest[13,1]" valueReference="1196" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1198 -->
    <ScalarVariable name="cilium[4].Frest[13,2]" valueReference="1197" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1199 -->
    <ScalarVariable name="cilium[4].Frest[13,3]" valueReference="1198" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1200 -->
    <ScalarVariable name="cilium[4].Frest[14,1]" valueReference="1199" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1201 -->
    <ScalarVariable name="cilium[4].Frest[14,2]" valueReference="1200" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1202 -->
    <ScalarVariable name="cilium[4].Frest[14,3]" valueReference="1201" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1203 -->
    <ScalarVariable name="cilium[4].Frest[15,1]" valueReference="1202" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1204 -->
    <ScalarVariable name="cilium[4].Frest[15,2]" valueReference="1203" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1205 -->
    <ScalarVariable name="cilium[4].Frest[15,3]" valueReference="1204" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1206 -->
    <ScalarVariable name="cilium[4].Frest[16,1]" valueReference="1205" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1207 -->
    <ScalarVariable name="cilium[4].Frest[16,2]" valueReference="1206" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1208 -->
    <ScalarVariable name="cilium[4].Frest[16,3]" valueReference="1207" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1209 -->
    <ScalarVariable name="cilium[4].Frest[17,1]" valueReference="1208" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1210 -->
    <ScalarVariable name="cilium[4].Frest[17,2]" valueReference="1209" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1211 -->
    <ScalarVariable name="cilium[4].Frest[17,3]" valueReference="1210" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1212 -->
    <ScalarVariable name="cilium[4].Frest[18,1]" valueReference="1211" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1213 -->
    <ScalarVariable name="cilium[4].Frest[18,2]" valueReference="1212" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1214 -->
    <ScalarVariable name="cilium[4].Frest[18,3]" valueReference="1213" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1215 -->
    <ScalarVariable name="cilium[4].Frest[19,1]" valueReference="1214" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1216 -->
    <ScalarVariable name="cilium[4].Frest[19,2]" valueReference="1215" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1217 -->
    <ScalarVariable name="cilium[4].Frest[19,3]" valueReference="1216" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1218 -->
    <ScalarVariable name="cilium[4].Frest[20,1]" valueReference="1217" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1219 -->
    <ScalarVariable name="cilium[4].Frest[20,2]" valueReference="1218" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1220 -->
    <ScalarVariable name="cilium[4].Frest[20,3]" valueReference="1219" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1221 -->
    <ScalarVariable name="cilium[4].Frest[21,1]" valueReference="1220" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1222 -->
    <ScalarVariable name="cilium[4].Frest[21,2]" valueReference="1221" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1223 -->
    <ScalarVariable name="cilium[4].Frest[21,3]" valueReference="1222" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 4" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1224 -->
    <ScalarVariable name="cilium[4].R[1,1,1]" valueReference="1223" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1225 -->
    <ScalarVariable name="cilium[4].R[1,1,2]" valueReference="1224" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1226 -->
    <ScalarVariable name="cilium[4].R[1,1,3]" valueReference="1225" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1227 -->
    <ScalarVariable name="cilium[4].R[1,2,1]" valueReference="1226" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1228 -->
    <ScalarVariable name="cilium[4].R[1,2,2]" valueReference="1227" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1229 -->
    <ScalarVariable name="cilium[4].R[1,2,3]" valueReference="1228" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1230 -->
    <ScalarVariable name="cilium[4].R[1,3,1]" valueReference="1229" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1231 -->
    <ScalarVariable name="cilium[4].R[1,3,2]" valueReference="1230" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1232 -->
    <ScalarVariable name="cilium[4].R[1,3,3]" valueReference="1231" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1233 -->
    <ScalarVariable name="cilium[4].R[2,1,1]" valueReference="1232" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1234 -->
    <ScalarVariable name="cilium[4].R[2,1,2]" valueReference="1233" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1235 -->
    <ScalarVariable name="cilium[4].R[2,1,3]" valueReference="1234" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1236 -->
    <ScalarVariable name="cilium[4].R[2,2,1]" valueReference="1235" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1237 -->
    <ScalarVariable name="cilium[4].R[2,2,2]" valueReference="1236" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1238 -->
    <ScalarVariable name="cilium[4].R[2,2,3]" valueReference="1237" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1239 -->
    <ScalarVariable name="cilium[4].R[2,3,1]" valueReference="1238" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1240 -->
    <ScalarVariable name="cilium[4].R[2,3,2]" valueReference="1239" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1241 -->
    <ScalarVariable name="cilium[4].R[2,3,3]" valueReference="1240" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1242 -->
    <ScalarVariable name="cilium[4].R[3,1,1]" valueReference="1241" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1243 -->
    <ScalarVariable name="cilium[4].R[3,1,2]" valueReference="1242" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1244 -->
    <ScalarVariable name="cilium[4].R[3,1,3]" valueReference="1243" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1245 -->
    <ScalarVariable name="cilium[4].R[3,2,1]" valueReference="1244" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1246 -->
    <ScalarVariable name="cilium[4].R[3,2,2]" valueReference="1245" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1247 -->
    <ScalarVariable name="cilium[4].R[3,2,3]" valueReference="1246" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1248 -->
    <ScalarVariable name="cilium[4].R[3,3,1]" valueReference="1247" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1249 -->
    <ScalarVariable name="cilium[4].R[3,3,2]" valueReference="1248" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1250 -->
    <ScalarVariable name="cilium[4].R[3,3,3]" valueReference="1249" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1251 -->
    <ScalarVariable name="cilium[4].R[4,1,1]" valueReference="1250" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1252 -->
    <ScalarVariable name="cilium[4].R[4,1,2]" valueReference="1251" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1253 -->
    <ScalarVariable name="cilium[4].R[4,1,3]" valueReference="1252" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1254 -->
    <ScalarVariable name="cilium[4].R[4,2,1]" valueReference="1253" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1255 -->
    <ScalarVariable name="cilium[4].R[4,2,2]" valueReference="1254" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1256 -->
    <ScalarVariable name="cilium[4].R[4,2,3]" valueReference="1255" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1257 -->
    <ScalarVariable name="cilium[4].R[4,3,1]" valueReference="1256" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1258 -->
    <ScalarVariable name="cilium[4].R[4,3,2]" valueReference="1257" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1259 -->
    <ScalarVariable name="cilium[4].R[4,3,3]" valueReference="1258" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1260 -->
    <ScalarVariable name="cilium[4].R[5,1,1]" valueReference="1259" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1261 -->
    <ScalarVariable name="cilium[4].R[5,1,2]" valueReference="1260" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1262 -->
    <ScalarVariable name="cilium[4].R[5,1,3]" valueReference="1261" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1263 -->
    <ScalarVariable name="cilium[4].R[5,2,1]" valueReference="1262" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1264 -->
    <ScalarVariable name="cilium[4].R[5,2,2]" valueReference="1263" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1265 -->
    <ScalarVariable name="cilium[4].R[5,2,3]" valueReference="1264" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1266 -->
    <ScalarVariable name="cilium[4].R[5,3,1]" valueReference="1265" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1267 -->
    <ScalarVariable name="cilium[4].R[5,3,2]" valueReference="1266" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1268 -->
    <ScalarVariable name="cilium[4].R[5,3,3]" valueReference="1267" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1269 -->
    <ScalarVariable name="cilium[4].R[6,1,1]" valueReference="1268" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1270 -->
    <ScalarVariable name="cilium[4].R[6,1,2]" valueReference="1269" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1271 -->
    <ScalarVariable name="cilium[4].R[6,1,3]" valueReference="1270" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1272 -->
    <ScalarVariable name="cilium[4].R[6,2,1]" valueReference="1271" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1273 -->
    <ScalarVariable name="cilium[4].R[6,2,2]" valueReference="1272" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1274 -->
    <ScalarVariable name="cilium[4].R[6,2,3]" valueReference="1273" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1275 -->
    <ScalarVariable name="cilium[4].R[6,3,1]" valueReference="1274" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1276 -->
    <ScalarVariable name="cilium[4].R[6,3,2]" valueReference="1275" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1277 -->
    <ScalarVariable name="cilium[4].R[6,3,3]" valueReference="1276" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1278 -->
    <ScalarVariable name="cilium[4].R[7,1,1]" valueReference="1277" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1279 -->
    <ScalarVariable name="cilium[4].R[7,1,2]" valueReference="1278" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1280 -->
    <ScalarVariable name="cilium[4].R[7,1,3]" valueReference="1279" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1281 -->
    <ScalarVariable name="cilium[4].R[7,2,1]" valueReference="1280" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1282 -->
    <ScalarVariable name="cilium[4].R[7,2,2]" valueReference="1281" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1283 -->
    <ScalarVariable name="cilium[4].R[7,2,3]" valueReference="1282" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1284 -->
    <ScalarVariable name="cilium[4].R[7,3,1]" valueReference="1283" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1285 -->
    <ScalarVariable name="cilium[4].R[7,3,2]" valueReference="1284" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1286 -->
    <ScalarVariable name="cilium[4].R[7,3,3]" valueReference="1285" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1287 -->
    <ScalarVariable name="cilium[4].R[8,1,1]" valueReference="1286" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1288 -->
    <ScalarVariable name="cilium[4].R[8,1,2]" valueReference="1287" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1289 -->
    <ScalarVariable name="cilium[4].R[8,1,3]" valueReference="1288" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1290 -->
    <ScalarVariable name="cilium[4].R[8,2,1]" valueReference="1289" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1291 -->
    <ScalarVariable name="cilium[4].R[8,2,2]" valueReference="1290" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1292 -->
    <ScalarVariable name="cilium[4].R[8,2,3]" valueReference="1291" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1293 -->
    <ScalarVariable name="cilium[4].R[8,3,1]" valueReference="1292" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1294 -->
    <ScalarVariable name="cilium[4].R[8,3,2]" valueReference="1293" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1295 -->
    <ScalarVariable name="cilium[4].R[8,3,3]" valueReference="1294" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1296 -->
    <ScalarVariable name="cilium[4].R[9,1,1]" valueReference="1295" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1297 -->
    <ScalarVariable name="cilium[4].R[9,1,2]" valueReference="1296" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1298 -->
    <ScalarVariable name="cilium[4].R[9,1,3]" valueReference="1297" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1299 -->
    <ScalarVariable name="cilium[4].R[9,2,1]" valueReference="1298" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1300 -->
    <ScalarVariable name="cilium[4].R[9,2,2]" valueReference="1299" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1301 -->
    <ScalarVariable name="cilium[4].R[9,2,3]" valueReference="1300" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1302 -->
    <ScalarVariable name="cilium[4].R[9,3,1]" valueReference="1301" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1303 -->
    <ScalarVariable name="cilium[4].R[9,3,2]" valueReference="1302" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1304 -->
    <ScalarVariable name="cilium[4].R[9,3,3]" valueReference="1303" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1305 -->
    <ScalarVariable name="cilium[4].R[10,1,1]" valueReference="1304" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1306 -->
    <ScalarVariable name="cilium[4].R[10,1,2]" valueReference="1305" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1307 -->
    <ScalarVariable name="cilium[4].R[10,1,3]" valueReference="1306" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1308 -->
    <ScalarVariable name="cilium[4].R[10,2,1]" valueReference="1307" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1309 -->
    <ScalarVariable name="cilium[4].R[10,2,2]" valueReference="1308" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1310 -->
    <ScalarVariable name="cilium[4].R[10,2,3]" valueReference="1309" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1311 -->
    <ScalarVariable name="cilium[4].R[10,3,1]" valueReference="1310" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1312 -->
    <ScalarVariable name="cilium[4].R[10,3,2]" valueReference="1311" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1313 -->
    <ScalarVariable name="cilium[4].R[10,3,3]" valueReference="1312" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1314 -->
    <ScalarVariable name="cilium[4].R[11,1,1]" valueReference="1313" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1315 -->
    <ScalarVariable name="cilium[4].R[11,1,2]" valueReference="1314" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1316 -->
    <ScalarVariable name="cilium[4].R[11,1,3]" valueReference="1315" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1317 -->
    <ScalarVariable name="cilium[4].R[11,2,1]" valueReference="1316" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1318 -->
    <ScalarVariable name="cilium[4].R[11,2,2]" valueReference="1317" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1319 -->
    <ScalarVariable name="cilium[4].R[11,2,3]" valueReference="1318" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1320 -->
    <ScalarVariable name="cilium[4].R[11,3,1]" valueReference="1319" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1321 -->
    <ScalarVariable name="cilium[4].R[11,3,2]" valueReference="1320" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1322 -->
    <ScalarVariable name="cilium[4].R[11,3,3]" valueReference="1321" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1323 -->
    <ScalarVariable name="cilium[4].R[12,1,1]" valueReference="1322" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1324 -->
    <ScalarVariable name="cilium[4].R[12,1,2]" valueReference="1323" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1325 -->
    <ScalarVariable name="cilium[4].R[12,1,3]" valueReference="1324" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1326 -->
    <ScalarVariable name="cilium[4].R[12,2,1]" valueReference="1325" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1327 -->
    <ScalarVariable name="cilium[4].R[12,2,2]" valueReference="1326" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1328 -->
    <ScalarVariable name="cilium[4].R[12,2,3]" valueReference="1327" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1329 -->
    <ScalarVariable name="cilium[4].R[12,3,1]" valueReference="1328" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1330 -->
    <ScalarVariable name="cilium[4].R[12,3,2]" valueReference="1329" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1331 -->
    <ScalarVariable name="cilium[4].R[12,3,3]" valueReference="1330" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1332 -->
    <ScalarVariable name="cilium[4].R[13,1,1]" valueReference="1331" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1333 -->
    <ScalarVariable name="cilium[4].R[13,1,2]" valueReference="1332" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1334 -->
    <ScalarVariable name="cilium[4].R[13,1,3]" valueReference="1333" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1335 -->
    <ScalarVariable name="cilium[4].R[13,2,1]" valueReference="1334" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1336 -->
    <ScalarVariable name="cilium[4].R[13,2,2]" valueReference="1335" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1337 -->
    <ScalarVariable name="cilium[4].R[13,2,3]" valueReference="1336" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1338 -->
    <ScalarVariable name="cilium[4].R[13,3,1]" valueReference="1337" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1339 -->
    <ScalarVariable name="cilium[4].R[13,3,2]" valueReference="1338" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1340 -->
    <ScalarVariable name="cilium[4].R[13,3,3]" valueReference="1339" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1341 -->
    <ScalarVariable name="cilium[4].R[14,1,1]" valueReference="1340" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1342 -->
    <ScalarVariable name="cilium[4].R[14,1,2]" valueReference="1341" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1343 -->
    <ScalarVariable name="cilium[4].R[14,1,3]" valueReference="1342" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1344 -->
    <ScalarVariable name="cilium[4].R[14,2,1]" valueReference="1343" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1345 -->
    <ScalarVariable name="cilium[4].R[14,2,2]" valueReference="1344" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1346 -->
    <ScalarVariable name="cilium[4].R[14,2,3]" valueReference="1345" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1347 -->
    <ScalarVariable name="cilium[4].R[14,3,1]" valueReference="1346" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1348 -->
    <ScalarVariable name="cilium[4].R[14,3,2]" valueReference="1347" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1349 -->
    <ScalarVariable name="cilium[4].R[14,3,3]" valueReference="1348" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1350 -->
    <ScalarVariable name="cilium[4].R[15,1,1]" valueReference="1349" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1351 -->
    <ScalarVariable name="cilium[4].R[15,1,2]" valueReference="1350" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1352 -->
    <ScalarVariable name="cilium[4].R[15,1,3]" valueReference="1351" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1353 -->
    <ScalarVariable name="cilium[4].R[15,2,1]" valueReference="1352" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1354 -->
    <ScalarVariable name="cilium[4].R[15,2,2]" valueReference="1353" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1355 -->
    <ScalarVariable name="cilium[4].R[15,2,3]" valueReference="1354" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1356 -->
    <ScalarVariable name="cilium[4].R[15,3,1]" valueReference="1355" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1357 -->
    <ScalarVariable name="cilium[4].R[15,3,2]" valueReference="1356" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1358 -->
    <ScalarVariable name="cilium[4].R[15,3,3]" valueReference="1357" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1359 -->
    <ScalarVariable name="cilium[4].R[16,1,1]" valueReference="1358" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1360 -->
    <ScalarVariable name="cilium[4].R[16,1,2]" valueReference="1359" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1361 -->
    <ScalarVariable name="cilium[4].R[16,1,3]" valueReference="1360" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1362 -->
    <ScalarVariable name="cilium[4].R[16,2,1]" valueReference="1361" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1363 -->
    <ScalarVariable name="cilium[4].R[16,2,2]" valueReference="1362" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1364 -->
    <ScalarVariable name="cilium[4].R[16,2,3]" valueReference="1363" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1365 -->
    <ScalarVariable name="cilium[4].R[16,3,1]" valueReference="1364" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1366 -->
    <ScalarVariable name="cilium[4].R[16,3,2]" valueReference="1365" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1367 -->
    <ScalarVariable name="cilium[4].R[16,3,3]" valueReference="1366" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1368 -->
    <ScalarVariable name="cilium[4].R[17,1,1]" valueReference="1367" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1369 -->
    <ScalarVariable name="cilium[4].R[17,1,2]" valueReference="1368" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1370 -->
    <ScalarVariable name="cilium[4].R[17,1,3]" valueReference="1369" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1371 -->
    <ScalarVariable name="cilium[4].R[17,2,1]" valueReference="1370" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1372 -->
    <ScalarVariable name="cilium[4].R[17,2,2]" valueReference="1371" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1373 -->
    <ScalarVariable name="cilium[4].R[17,2,3]" valueReference="1372" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1374 -->
    <ScalarVariable name="cilium[4].R[17,3,1]" valueReference="1373" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1375 -->
    <ScalarVariable name="cilium[4].R[17,3,2]" valueReference="1374" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1376 -->
    <ScalarVariable name="cilium[4].R[17,3,3]" valueReference="1375" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1377 -->
    <ScalarVariable name="cilium[4].R[18,1,1]" valueReference="1376" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1378 -->
    <ScalarVariable name="cilium[4].R[18,1,2]" valueReference="1377" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1379 -->
    <ScalarVariable name="cilium[4].R[18,1,3]" valueReference="1378" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1380 -->
    <ScalarVariable name="cilium[4].R[18,2,1]" valueReference="1379" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1381 -->
    <ScalarVariable name="cilium[4].R[18,2,2]" valueReference="1380" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1382 -->
    <ScalarVariable name="cilium[4].R[18,2,3]" valueReference="1381" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1383 -->
    <ScalarVariable name="cilium[4].R[18,3,1]" valueReference="1382" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1384 -->
    <ScalarVariable name="cilium[4].R[18,3,2]" valueReference="1383" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1385 -->
    <ScalarVariable name="cilium[4].R[18,3,3]" valueReference="1384" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1386 -->
    <ScalarVariable name="cilium[4].R[19,1,1]" valueReference="1385" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1387 -->
    <ScalarVariable name="cilium[4].R[19,1,2]" valueReference="1386" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1388 -->
    <ScalarVariable name="cilium[4].R[19,1,3]" valueReference="1387" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1389 -->
    <ScalarVariable name="cilium[4].R[19,2,1]" valueReference="1388" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1390 -->
    <ScalarVariable name="cilium[4].R[19,2,2]" valueReference="1389" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1391 -->
    <ScalarVariable name="cilium[4].R[19,2,3]" valueReference="1390" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1392 -->
    <ScalarVariable name="cilium[4].R[19,3,1]" valueReference="1391" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1393 -->
    <ScalarVariable name="cilium[4].R[19,3,2]" valueReference="1392" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1394 -->
    <ScalarVariable name="cilium[4].R[19,3,3]" valueReference="1393" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1395 -->
    <ScalarVariable name="cilium[4].R[20,1,1]" valueReference="1394" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1396 -->
    <ScalarVariable name="cilium[4].R[20,1,2]" valueReference="1395" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1397 -->
    <ScalarVariable name="cilium[4].R[20,1,3]" valueReference="1396" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1398 -->
    <ScalarVariable name="cilium[4].R[20,2,1]" valueReference="1397" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1399 -->
    <ScalarVariable name="cilium[4].R[20,2,2]" valueReference="1398" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1400 -->
    <ScalarVariable name="cilium[4].R[20,2,3]" valueReference="1399" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1401 -->
    <ScalarVariable name="cilium[4].R[20,3,1]" valueReference="1400" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1402 -->
    <ScalarVariable name="cilium[4].R[20,3,2]" valueReference="1401" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1403 -->
    <ScalarVariable name="cilium[4].R[20,3,3]" valueReference="1402" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1404 -->
    <ScalarVariable name="cilium[4].R[21,1,1]" valueReference="1403" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1405 -->
    <ScalarVariable name="cilium[4].R[21,1,2]" valueReference="1404" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1406 -->
    <ScalarVariable name="cilium[4].R[21,1,3]" valueReference="1405" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1407 -->
    <ScalarVariable name="cilium[4].R[21,2,1]" valueReference="1406" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1408 -->
    <ScalarVariable name="cilium[4].R[21,2,2]" valueReference="1407" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1409 -->
    <ScalarVariable name="cilium[4].R[21,2,3]" valueReference="1408" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1410 -->
    <ScalarVariable name="cilium[4].R[21,3,1]" valueReference="1409" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1411 -->
    <ScalarVariable name="cilium[4].R[21,3,2]" valueReference="1410" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1412 -->
    <ScalarVariable name="cilium[4].R[21,3,3]" valueReference="1411" description="Resistance tensor of the node, R = -dF/dv of cilium 4" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1413 -->
    <ScalarVariable name="cilium[4].r[1,1]" valueReference="1412" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1414 -->
    <ScalarVariable name="cilium[4].r[1,2]" valueReference="1413" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1415 -->
    <ScalarVariable name="cilium[4].r[1,3]" valueReference="1414" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1416 -->
    <ScalarVariable name="cilium[4].r[2,1]" valueReference="1415" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1417 -->
    <ScalarVariable name="cilium[4].r[2,2]" valueReference="1416" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1418 -->
    <ScalarVariable name="cilium[4].r[2,3]" valueReference="1417" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1419 -->
    <ScalarVariable name="cilium[4].r[3,1]" valueReference="1418" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1420 -->
    <ScalarVariable name="cilium[4].r[3,2]" valueReference="1419" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1421 -->
    <ScalarVariable name="cilium[4].r[3,3]" valueReference="1420" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1422 -->
    <ScalarVariable name="cilium[4].r[4,1]" valueReference="1421" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1423 -->
    <ScalarVariable name="cilium[4].r[4,2]" valueReference="1422" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1424 -->
    <ScalarVariable name="cilium[4].r[4,3]" valueReference="1423" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1425 -->
    <ScalarVariable name="cilium[4].r[5,1]" valueReference="1424" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1426 -->
    <ScalarVariable name="cilium[4].r[5,2]" valueReference="1425" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1427 -->
    <ScalarVariable name="cilium[4].r[5,3]" valueReference="1426" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1428 -->
    <ScalarVariable name="cilium[4].r[6,1]" valueReference="1427" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1429 -->
    <ScalarVariable name="cilium[4].r[6,2]" valueReference="1428" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1430 -->
    <ScalarVariable name="cilium[4].r[6,3]" valueReference="1429" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1431 -->
    <ScalarVariable name="cilium[4].r[7,1]" valueReference="1430" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1432 -->
    <ScalarVariable name="cilium[4].r[7,2]" valueReference="1431" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1433 -->
    <ScalarVariable name="cilium[4].r[7,3]" valueReference="1432" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1434 -->
    <ScalarVariable name="cilium[4].r[8,1]" valueReference="1433" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1435 -->
    <ScalarVariable name="cilium[4].r[8,2]" valueReference="1434" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1436 -->
    <ScalarVariable name="cilium[4].r[8,3]" valueReference="1435" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1437 -->
    <ScalarVariable name="cilium[4].r[9,1]" valueReference="1436" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1438 -->
    <ScalarVariable name="cilium[4].r[9,2]" valueReference="1437" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1439 -->
    <ScalarVariable name="cilium[4].r[9,3]" valueReference="1438" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1440 -->
    <ScalarVariable name="cilium[4].r[10,1]" valueReference="1439" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1441 -->
    <ScalarVariable name="cilium[4].r[10,2]" valueReference="1440" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1442 -->
    <ScalarVariable name="cilium[4].r[10,3]" valueReference="1441" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1443 -->
    <ScalarVariable name="cilium[4].r[11,1]" valueReference="1442" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1444 -->
    <ScalarVariable name="cilium[4].r[11,2]" valueReference="1443" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1445 -->
    <ScalarVariable name="cilium[4].r[11,3]" valueReference="1444" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1446 -->
    <ScalarVariable name="cilium[4].r[12,1]" valueReference="1445" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1447 -->
    <ScalarVariable name="cilium[4].r[12,2]" valueReference="1446" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1448 -->
    <ScalarVariable name="cilium[4].r[12,3]" valueReference="1447" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1449 -->
    <ScalarVariable name="cilium[4].r[13,1]" valueReference="1448" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1450 -->
    <ScalarVariable name="cilium[4].r[13,2]" valueReference="1449" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1451 -->
    <ScalarVariable name="cilium[4].r[13,3]" valueReference="1450" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1452 -->
    <ScalarVariable name="cilium[4].r[14,1]" valueReference="1451" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1453 -->
    <ScalarVariable name="cilium[4].r[14,2]" valueReference="1452" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1454 -->
    <ScalarVariable name="cilium[4].r[14,3]" valueReference="1453" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1455 -->
    <ScalarVariable name="cilium[4].r[15,1]" valueReference="1454" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1456 -->
    <ScalarVariable name="cilium[4].r[15,2]" valueReference="1455" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1457 -->
    <ScalarVariable name="cilium[4].r[15,3]" valueReference="1456" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1458 -->
    <ScalarVariable name="cilium[4].r[16,1]" valueReference="1457" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1459 -->
    <ScalarVariable name="cilium[4].r[16,2]" valueReference="1458" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1460 -->
    <ScalarVariable name="cilium[4].r[16,3]" valueReference="1459" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1461 -->
    <ScalarVariable name="cilium[4].r[17,1]" valueReference="1460" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1462 -->
    <ScalarVariable name="cilium[4].r[17,2]" valueReference="1461" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1463 -->
    <ScalarVariable name="cilium[4].r[17,3]" valueReference="1462" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1464 -->
    <ScalarVariable name="cilium[4].r[18,1]" valueReference="1463" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1465 -->
    <ScalarVariable name="cilium[4].r[18,2]" valueReference="1464" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1466 -->
    <ScalarVariable name="cilium[4].r[18,3]" valueReference="1465" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1467 -->
    <ScalarVariable name="cilium[4].r[19,1]" valueReference="1466" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1468 -->
    <ScalarVariable name="cilium[4].r[19,2]" valueReference="1467" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1469 -->
    <ScalarVariable name="cilium[4].r[19,3]" valueReference="1468" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1470 -->
    <ScalarVariable name="cilium[4].r[20,1]" valueReference="1469" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1471 -->
    <ScalarVariable name="cilium[4].r[20,2]" valueReference="1470" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1472 -->
    <ScalarVariable name="cilium[4].r[20,3]" valueReference="1471" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1473 -->
    <ScalarVariable name="cilium[4].r[21,1]" valueReference="1472" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1474 -->
    <ScalarVariable name="cilium[4].r[21,2]" valueReference="1473" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1475 -->
    <ScalarVariable name="cilium[4].r[21,3]" valueReference="1474" description="Node position of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1476 -->
    <ScalarVariable name="cilium[4].v[1,1]" valueReference="1475" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1477 -->
    <ScalarVariable name="cilium[4].v[1,2]" valueReference="1476" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1478 -->
    <ScalarVariable name="cilium[4].v[1,3]" valueReference="1477" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1479 -->
    <ScalarVariable name="cilium[4].v[2,1]" valueReference="1478" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1480 -->
    <ScalarVariable name="cilium[4].v[2,2]" valueReference="1479" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1481 -->
    <ScalarVariable name="cilium[4].v[2,3]" valueReference="1480" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1482 -->
    <ScalarVariable name="cilium[4].v[3,1]" valueReference="1481" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1483 -->
    <ScalarVariable name="cilium[4].v[3,2]" valueReference="1482" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1484 -->
    <ScalarVariable name="cilium[4].v[3,3]" valueReference="1483" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1485 -->
    <ScalarVariable name="cilium[4].v[4,1]" valueReference="1484" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1486 -->
    <ScalarVariable name="cilium[4].v[4,2]" valueReference="1485" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1487 -->
    <ScalarVariable name="cilium[4].v[4,3]" valueReference="1486" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1488 -->
    <ScalarVariable name="cilium[4].v[5,1]" valueReference="1487" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1489 -->
    <ScalarVariable name="cilium[4].v[5,2]" valueReference="1488" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1490 -->
    <ScalarVariable name="cilium[4].v[5,3]" valueReference="1489" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1491 -->
    <ScalarVariable name="cilium[4].v[6,1]" valueReference="1490" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1492 -->
    <ScalarVariable name="cilium[4].v[6,2]" valueReference="1491" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1493 -->
    <ScalarVariable name="cilium[4].v[6,3]" valueReference="1492" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1494 -->
    <ScalarVariable name="cilium[4].v[7,1]" valueReference="1493" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1495 -->
    <ScalarVariable name="cilium[4].v[7,2]" valueReference="1494" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1496 -->
    <ScalarVariable name="cilium[4].v[7,3]" valueReference="1495" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1497 -->
    <ScalarVariable name="cilium[4].v[8,1]" valueReference="1496" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1498 -->
    <ScalarVariable name="cilium[4].v[8,2]" valueReference="1497" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1499 -->
    <ScalarVariable name="cilium[4].v[8,3]" valueReference="1498" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1500 -->
    <ScalarVariable name="cilium[4].v[9,1]" valueReference="1499" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1501 -->
    <ScalarVariable name="cilium[4].v[9,2]" valueReference="1500" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1502 -->
    <ScalarVariable name="cilium[4].v[9,3]" valueReference="1501" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1503 -->
    <ScalarVariable name="cilium[4].v[10,1]" valueReference="1502" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1504 -->
    <ScalarVariable name="cilium[4].v[10,2]" valueReference="1503" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1505 -->
    <ScalarVariable name="cilium[4].v[10,3]" valueReference="1504" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1506 -->
    <ScalarVariable name="cilium[4].v[11,1]" valueReference="1505" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1507 -->
    <ScalarVariable name="cilium[4].v[11,2]" valueReference="1506" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1508 -->
    <ScalarVariable name="cilium[4].v[11,3]" valueReference="1507" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1509 -->
    <ScalarVariable name="cilium[4].v[12,1]" valueReference="1508" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1510 -->
    <ScalarVariable name="cilium[4].v[12,2]" valueReference="1509" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1511 -->
    <ScalarVariable name="cilium[4].v[12,3]" valueReference="1510" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1512 -->
    <ScalarVariable name="cilium[4].v[13,1]" valueReference="1511" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1513 -->
    <ScalarVariable name="cilium[4].v[13,2]" valueReference="1512" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1514 -->
    <ScalarVariable name="cilium[4].v[13,3]" valueReference="1513" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1515 -->
    <ScalarVariable name="cilium[4].v[14,1]" valueReference="1514" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1516 -->
    <ScalarVariable name="cilium[4].v[14,2]" valueReference="1515" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1517 -->
    <ScalarVariable name="cilium[4].v[14,3]" valueReference="1516" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1518 -->
    <ScalarVariable name="cilium[4].v[15,1]" valueReference="1517" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1519 -->
    <ScalarVariable name="cilium[4].v[15,2]" valueReference="1518" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1520 -->
    <ScalarVariable name="cilium[4].v[15,3]" valueReference="1519" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1521 -->
    <ScalarVariable name="cilium[4].v[16,1]" valueReference="1520" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1522 -->
    <ScalarVariable name="cilium[4].v[16,2]" valueReference="1521" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1523 -->
    <ScalarVariable name="cilium[4].v[16,3]" valueReference="1522" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1524 -->
    <ScalarVariable name="cilium[4].v[17,1]" valueReference="1523" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1525 -->
    <ScalarVariable name="cilium[4].v[17,2]" valueReference="1524" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1526 -->
    <ScalarVariable name="cilium[4].v[17,3]" valueReference="1525" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1527 -->
    <ScalarVariable name="cilium[4].v[18,1]" valueReference="1526" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1528 -->
    <ScalarVariable name="cilium[4].v[18,2]" valueReference="1527" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1529 -->
    <ScalarVariable name="cilium[4].v[18,3]" valueReference="1528" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1530 -->
    <ScalarVariable name="cilium[4].v[19,1]" valueReference="1529" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1531 -->
    <ScalarVariable name="cilium[4].v[19,2]" valueReference="1530" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1532 -->
    <ScalarVariable name="cilium[4].v[19,3]" valueReference="1531" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1533 -->
    <ScalarVariable name="cilium[4].v[20,1]" valueReference="1532" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1534 -->
    <ScalarVariable name="cilium[4].v[20,2]" valueReference="1533" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1535 -->
    <ScalarVariable name="cilium[4].v[20,3]" valueReference="1534" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1536 -->
    <ScalarVariable name="cilium[4].v[21,1]" valueReference="1535" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1537 -->
    <ScalarVariable name="cilium[4].v[21,2]" valueReference="1536" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1538 -->
    <ScalarVariable name="cilium[4].v[21,3]" valueReference="1537" description="Node velocity of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1539 -->
    <ScalarVariable name="cilium[4].phase" valueReference="1538" description="Beat phase omega t - phi, unwrapped of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 1540 -->
    <ScalarVariable name="cilium[4].power" valueReference="1539" description="Mechanical power of the active forcing of cilium 4" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 1541 -->
    <ScalarVariable name="cilium[5].base[1]" valueReference="1540" description="Base position on the epithelium (x = 0) of cilium 5" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 1542 -->
    <ScalarVariable name="cilium[5].base[2]" valueReference="1541" description="Base position on the epithelium (x = 0) of cilium 5" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="8e-6"/></ScalarVariable>
    <!-- index 1543 -->
    <ScalarVariable name="cilium[5].base[3]" valueReference="1542" description="Base position on the epithelium (x = 0) of cilium 5" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 1544 -->
    <ScalarVariable name="cilium[5].phi" valueReference="1543" description="Phase phi of the active forcing, eq. (12) of cilium 5" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="3.141592653589793"/></ScalarVariable>
    <!-- index 1545 -->
    <ScalarVariable name="cilium[5].theta0" valueReference="1544" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 5" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 1546 -->
    <ScalarVariable name="cilium[5].Frest[1,1]" valueReference="1545" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1547 -->
    <ScalarVariable name="cilium[5].Frest[1,2]" valueReference="1546" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1548 -->
    <ScalarVariable name="cilium[5].Frest[1,3]" valueReference="1547" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1549 -->
    <ScalarVariable name="cilium[5].Frest[2,1]" valueReference="1548" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1550 -->
    <ScalarVariable name="cilium[5].Frest[2,2]" valueReference="1549" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1551 -->
    <ScalarVariable name="cilium[5].Frest[2,3]" valueReference="1550" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1552 -->
    <ScalarVariable name="cilium[5].Frest[3,1]" valueReference="1551" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1553 -->
    <ScalarVariable name="cilium[5].Frest[3,2]" valueReference="1552" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1554 -->
    <ScalarVariable name="cilium[5].Frest[3,3]" valueReference="1553" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1555 -->
    <ScalarVariable name="cilium[5].Frest[4,1]" valueReference="1554" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1556 -->
    <ScalarVariable name="cilium[5].Frest[4,2]" valueReference="1555" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1557 -->
    <ScalarVariable name="cilium[5].Frest[4,3]" valueReference="1556" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1558 -->
    <ScalarVariable name="cilium[5].Frest[5,1]" valueReference="1557" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1559 -->
    <ScalarVariable name="cilium[5].Frest[5,2]" valueReference="1558" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1560 -->
    <ScalarVariable name="cilium[5].Frest[5,3]" valueReference="1559" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1561 -->
    <ScalarVariable name="cilium[5].Frest[6,1]" valueReference="1560" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1562 -->
    <ScalarVariable name="cilium[5].Frest[6,2]" valueReference="1561" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1563 -->
    <ScalarVariable name="cilium[5].Frest[6,3]" valueReference="1562" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1564 -->
    <ScalarVariable name="cilium[5].Frest[7,1]" valueReference="1563" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1565 -->
    <ScalarVariable name="cilium[5].Frest[7,2]" valueReference="1564" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1566 -->
    <ScalarVariable name="cilium[5].Frest[7,3]" valueReference="1565" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1567 -->
    <ScalarVariable name="cilium[5].Frest[8,1]" valueReference="1566" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1568 -->
    <ScalarVariable name="cilium[5].Frest[8,2]" valueReference="1567" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1569 -->
    <ScalarVariable name="cilium[5].Frest[8,3]" valueReference="1568" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1570 -->
    <ScalarVariable name="cilium[5].Frest[9,1]" valueReference="1569" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1571 -->
    <ScalarVariable name="cilium[5].Frest[9,2]" valueReference="1570" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1572 -->
    <ScalarVariable name="cilium[5].Frest[9,3]" valueReference="1571" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1573 -->
    <ScalarVariable name="cilium[5].Frest[10,1]" valueReference="1572" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1574 -->
    <ScalarVariable name="cilium[5].Frest[10,2]" valueReference="1573" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1575 -->
    <ScalarVariable name="cilium[5].Frest[10,3]" valueReference="1574" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1576 -->
    <ScalarVariable name="cilium[5].Frest[11,1]" valueReference="1575" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1577 -->
    <ScalarVariable name="cilium[5].Frest[11,2]" valueReference="1576" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1578 -->
    <ScalarVariable name="cilium[5].Frest[11,3]" valueReference="1577" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1579 -->
    <ScalarVariable name="cilium[5].Frest[12,1]" valueReference="1578" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1580 -->
    <ScalarVariable name="cilium[5].Frest[12,2]" valueReference="1579" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1581 -->
    <ScalarVariable name="cilium[5].Frest[12,3]" valueReference="1580" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1582 -->
    <ScalarVariable name="cilium[5].Frest[13,1]" valueReference="1581" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1583 -->
    <ScalarVariable name="cilium[5].Frest[13,2]" valueReference="1582" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1584 -->
    <ScalarVariable name="cilium[5].Frest[13,3]" valueReference="1583" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1585 -->
    <ScalarVariable name="cilium[5].Frest[14,1]" valueReference="1584" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1586 -->
    <ScalarVariable name="cilium[5].Frest[14,2]" valueReference="1585" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1587 -->
    <ScalarVariable name="cilium[5].Frest[14,3]" valueReference="1586" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1588 -->
    <ScalarVariable name="cilium[5].Frest[15,1]" valueReference="1587" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1589 -->
    <ScalarVariable name="cilium[5].Frest[15,2]" valueReference="1588" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1590 -->
    <ScalarVariable name="cilium[5].Frest[15,3]" valueReference="1589" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1591 -->
    <ScalarVariable name="cilium[5].Frest[16,1]" valueReference="1590" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1592 -->
    <ScalarVariable name="cilium[5].Frest[16,2]" valueReference="1591" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1593 -->
    <ScalarVariable name="cilium[5].Frest[16,3]" valueReference="1592" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1594 -->
    <ScalarVariable name="cilium[5].Frest[17,1]" valueReference="1593" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1595 -->
    <ScalarVariable name="cilium[5].Frest[17,2]" valueReference="1594" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1596 -->
    <ScalarVariable name="cilium[5].Frest[17,3]" valueReference="1595" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1597 -->
    <ScalarVariable name="cilium[5].Frest[18,1]" valueReference="1596" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1598 -->
    <ScalarVariable name="cilium[5].Frest[18,2]" valueReference="1597" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1599 -->
    <ScalarVariable name="cilium[5].Frest[18,3]" valueReference="1598" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1600 -->
    <ScalarVariable name="cilium[5].Frest[19,1]" valueReference="1599" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1601 -->
    <ScalarVariable name="cilium[5].Frest[19,2]" valueReference="1600" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1602 -->
    <ScalarVariable name="cilium[5].Frest[19,3]" valueReference="1601" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1603 -->
    <ScalarVariable name="cilium[5].Frest[20,1]" valueReference="1602" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1604 -->
    <ScalarVariable name="cilium[5].Frest[20,2]" valueReference="1603" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1605 -->
    <ScalarVariable name="cilium[5].Frest[20,3]" valueReference="1604" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1606 -->
    <ScalarVariable name="cilium[5].Frest[21,1]" valueReference="1605" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1607 -->
    <ScalarVariable name="cilium[5].Frest[21,2]" valueReference="1606" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1608 -->
    <ScalarVariable name="cilium[5].Frest[21,3]" valueReference="1607" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 5" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1609 -->
    <ScalarVariable name="cilium[5].R[1,1,1]" valueReference="1608" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1610 -->
    <ScalarVariable name="cilium[5].R[1,1,2]" valueReference="1609" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1611 -->
    <ScalarVariable name="cilium[5].R[1,1,3]" valueReference="1610" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1612 -->
    <ScalarVariable name="cilium[5].R[1,2,1]" valueReference="1611" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1613 -->
    <ScalarVariable name="cilium[5].R[1,2,2]" valueReference="1612" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1614 -->
    <ScalarVariable name="cilium[5].R[1,2,3]" valueReference="1613" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1615 -->
    <ScalarVariable name="cilium[5].R[1,3,1]" valueReference="1614" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1616 -->
    <ScalarVariable name="cilium[5].R[1,3,2]" valueReference="1615" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1617 -->
    <ScalarVariable name="cilium[5].R[1,3,3]" valueReference="1616" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1618 -->
    <ScalarVariable name="cilium[5].R[2,1,1]" valueReference="1617" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1619 -->
    <ScalarVariable name="cilium[5].R[2,1,2]" valueReference="1618" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1620 -->
    <ScalarVariable name="cilium[5].R[2,1,3]" valueReference="1619" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1621 -->
    <ScalarVariable name="cilium[5].R[2,2,1]" valueReference="1620" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1622 -->
    <ScalarVariable name="cilium[5].R[2,2,2]" valueReference="1621" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1623 -->
    <ScalarVariable name="cilium[5].R[2,2,3]" valueReference="1622" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1624 -->
    <ScalarVariable name="cilium[5].R[2,3,1]" valueReference="1623" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1625 -->
    <ScalarVariable name="cilium[5].R[2,3,2]" valueReference="1624" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1626 -->
    <ScalarVariable name="cilium[5].R[2,3,3]" valueReference="1625" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1627 -->
    <ScalarVariable name="cilium[5].R[3,1,1]" valueReference="1626" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1628 -->
    <ScalarVariable name="cilium[5].R[3,1,2]" valueReference="1627" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1629 -->
    <ScalarVariable name="cilium[5].R[3,1,3]" valueReference="1628" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1630 -->
    <ScalarVariable name="cilium[5].R[3,2,1]" valueReference="1629" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1631 -->
    <ScalarVariable name="cilium[5].R[3,2,2]" valueReference="1630" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1632 -->
    <ScalarVariable name="cilium[5].R[3,2,3]" valueReference="1631" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1633 -->
    <ScalarVariable name="cilium[5].R[3,3,1]" valueReference="1632" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1634 -->
    <ScalarVariable name="cilium[5].R[3,3,2]" valueReference="1633" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1635 -->
    <ScalarVariable name="cilium[5].R[3,3,3]" valueReference="1634" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1636 -->
    <ScalarVariable name="cilium[5].R[4,1,1]" valueReference="1635" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1637 -->
    <ScalarVariable name="cilium[5].R[4,1,2]" valueReference="1636" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1638 -->
    <ScalarVariable name="cilium[5].R[4,1,3]" valueReference="1637" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1639 -->
    <ScalarVariable name="cilium[5].R[4,2,1]" valueReference="1638" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1640 -->
    <ScalarVariable name="cilium[5].R[4,2,2]" valueReference="1639" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1641 -->
    <ScalarVariable name="cilium[5].R[4,2,3]" valueReference="1640" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1642 -->
    <ScalarVariable name="cilium[5].R[4,3,1]" valueReference="1641" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1643 -->
    <ScalarVariable name="cilium[5].R[4,3,2]" valueReference="1642" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1644 -->
    <ScalarVariable name="cilium[5].R[4,3,3]" valueReference="1643" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1645 -->
    <ScalarVariable name="cilium[5].R[5,1,1]" valueReference="1644" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1646 -->
    <ScalarVariable name="cilium[5].R[5,1,2]" valueReference="1645" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1647 -->
    <ScalarVariable name="cilium[5].R[5,1,3]" valueReference="1646" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1648 -->
    <ScalarVariable name="cilium[5].R[5,2,1]" valueReference="1647" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1649 -->
    <ScalarVariable name="cilium[5].R[5,2,2]" valueReference="1648" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1650 -->
    <ScalarVariable name="cilium[5].R[5,2,3]" valueReference="1649" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1651 -->
    <ScalarVariable name="cilium[5].R[5,3,1]" valueReference="1650" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1652 -->
    <ScalarVariable name="cilium[5].R[5,3,2]" valueReference="1651" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1653 -->
    <ScalarVariable name="cilium[5].R[5,3,3]" valueReference="1652" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1654 -->
    <ScalarVariable name="cilium[5].R[6,1,1]" valueReference="1653" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1655 -->
    <ScalarVariable name="cilium[5].R[6,1,2]" valueReference="1654" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1656 -->
    <ScalarVariable name="cilium[5].R[6,1,3]" valueReference="1655" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1657 -->
    <ScalarVariable name="cilium[5].R[6,2,1]" valueReference="1656" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1658 -->
    <ScalarVariable name="cilium[5].R[6,2,2]" valueReference="1657" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1659 -->
    <ScalarVariable name="cilium[5].R[6,2,3]" valueReference="1658" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1660 -->
    <ScalarVariable name="cilium[5].R[6,3,1]" valueReference="1659" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1661 -->
    <ScalarVariable name="cilium[5].R[6,3,2]" valueReference="1660" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1662 -->
    <ScalarVariable name="cilium[5].R[6,3,3]" valueReference="1661" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1663 -->
    <ScalarVariable name="cilium[5].R[7,1,1]" valueReference="1662" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1664 -->
    <ScalarVariable name="cilium[5].R[7,1,2]" valueReference="1663" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1665 -->
    <ScalarVariable name="cilium[5].R[7,1,3]" valueReference="1664" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1666 -->
    <ScalarVariable name="cilium[5].R[7,2,1]" valueReference="1665" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1667 -->
    <ScalarVariable name="cilium[5].R[7,2,2]" valueReference="1666" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1668 -->
    <ScalarVariable name="cilium[5].R[7,2,3]" valueReference="1667" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1669 -->
    <ScalarVariable name="cilium[5].R[7,3,1]" valueReference="1668" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1670 -->
    <ScalarVariable name="cilium[5].R[7,3,2]" valueReference="1669" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1671 -->
    <ScalarVariable name="cilium[5].R[7,3,3]" valueReference="1670" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1672 -->
    <ScalarVariable name="cilium[5].R[8,1,1]" valueReference="1671" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1673 -->
    <ScalarVariable name="cilium[5].R[8,1,2]" valueReference="1672" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1674 -->
    <ScalarVariable name="cilium[5].R[8,1,3]" valueReference="1673" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1675 -->
    <ScalarVariable name="cilium[5].R[8,2,1]" valueReference="1674" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1676 -->
    <ScalarVariable name="cilium[5].R[8,2,2]" valueReference="1675" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1677 -->
    <ScalarVariable name="cilium[5].R[8,2,3]" valueReference="1676" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1678 -->
    <ScalarVariable name="cilium[5].R[8,3,1]" valueReference="1677" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1679 -->
    <ScalarVariable name="cilium[5].R[8,3,2]" valueReference="1678" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1680 -->
    <ScalarVariable name="cilium[5].R[8,3,3]" valueReference="1679" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1681 -->
    <ScalarVariable name="cilium[5].R[9,1,1]" valueReference="1680" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1682 -->
    <ScalarVariable name="cilium[5].R[9,1,2]" valueReference="1681" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1683 -->
    <ScalarVariable name="cilium[5].R[9,1,3]" valueReference="1682" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1684 -->
    <ScalarVariable name="cilium[5].R[9,2,1]" valueReference="1683" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1685 -->
    <ScalarVariable name="cilium[5].R[9,2,2]" valueReference="1684" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1686 -->
    <ScalarVariable name="cilium[5].R[9,2,3]" valueReference="1685" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1687 -->
    <ScalarVariable name="cilium[5].R[9,3,1]" valueReference="1686" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1688 -->
    <ScalarVariable name="cilium[5].R[9,3,2]" valueReference="1687" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1689 -->
    <ScalarVariable name="cilium[5].R[9,3,3]" valueReference="1688" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1690 -->
    <ScalarVariable name="cilium[5].R[10,1,1]" valueReference="1689" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1691 -->
    <ScalarVariable name="cilium[5].R[10,1,2]" valueReference="1690" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1692 -->
    <ScalarVariable name="cilium[5].R[10,1,3]" valueReference="1691" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1693 -->
    <ScalarVariable name="cilium[5].R[10,2,1]" valueReference="1692" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1694 -->
    <ScalarVariable name="cilium[5].R[10,2,2]" valueReference="1693" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1695 -->
    <ScalarVariable name="cilium[5].R[10,2,3]" valueReference="1694" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1696 -->
    <ScalarVariable name="cilium[5].R[10,3,1]" valueReference="1695" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1697 -->
    <ScalarVariable name="cilium[5].R[10,3,2]" valueReference="1696" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1698 -->
    <ScalarVariable name="cilium[5].R[10,3,3]" valueReference="1697" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1699 -->
    <ScalarVariable name="cilium[5].R[11,1,1]" valueReference="1698" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1700 -->
    <ScalarVariable name="cilium[5].R[11,1,2]" valueReference="1699" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1701 -->
    <ScalarVariable name="cilium[5].R[11,1,3]" valueReference="1700" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1702 -->
    <ScalarVariable name="cilium[5].R[11,2,1]" valueReference="1701" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1703 -->
    <ScalarVariable name="cilium[5].R[11,2,2]" valueReference="1702" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1704 -->
    <ScalarVariable name="cilium[5].R[11,2,3]" valueReference="1703" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1705 -->
    <ScalarVariable name="cilium[5].R[11,3,1]" valueReference="1704" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1706 -->
    <ScalarVariable name="cilium[5].R[11,3,2]" valueReference="1705" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1707 -->
    <ScalarVariable name="cilium[5].R[11,3,3]" valueReference="1706" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1708 -->
    <ScalarVariable name="cilium[5].R[12,1,1]" valueReference="1707" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1709 -->
    <ScalarVariable name="cilium[5].R[12,1,2]" valueReference="1708" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1710 -->
    <ScalarVariable name="cilium[5].R[12,1,3]" valueReference="1709" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1711 -->
    <ScalarVariable name="cilium[5].R[12,2,1]" valueReference="1710" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1712 -->
    <ScalarVariable name="cilium[5].R[12,2,2]" valueReference="1711" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1713 -->
    <ScalarVariable name="cilium[5].R[12,2,3]" valueReference="1712" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1714 -->
    <ScalarVariable name="cilium[5].R[12,3,1]" valueReference="1713" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1715 -->
    <ScalarVariable name="cilium[5].R[12,3,2]" valueReference="1714" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1716 -->
    <ScalarVariable name="cilium[5].R[12,3,3]" valueReference="1715" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1717 -->
    <ScalarVariable name="cilium[5].R[13,1,1]" valueReference="1716" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1718 -->
    <ScalarVariable name="cilium[5].R[13,1,2]" valueReference="1717" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1719 -->
    <ScalarVariable name="cilium[5].R[13,1,3]" valueReference="1718" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1720 -->
    <ScalarVariable name="cilium[5].R[13,2,1]" valueReference="1719" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1721 -->
    <ScalarVariable name="cilium[5].R[13,2,2]" valueReference="1720" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1722 -->
    <ScalarVariable name="cilium[5].R[13,2,3]" valueReference="1721" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1723 -->
    <ScalarVariable name="cilium[5].R[13,3,1]" valueReference="1722" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1724 -->
    <ScalarVariable name="cilium[5].R[13,3,2]" valueReference="1723" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1725 -->
    <ScalarVariable name="cilium[5].R[13,3,3]" valueReference="1724" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1726 -->
    <ScalarVariable name="cilium[5].R[14,1,1]" valueReference="1725" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1727 -->
    <ScalarVariable name="cilium[5].R[14,1,2]" valueReference="1726" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1728 -->
    <ScalarVariable name="cilium[5].R[14,1,3]" valueReference="1727" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1729 -->
    <ScalarVariable name="cilium[5].R[14,2,1]" valueReference="1728" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1730 -->
    <ScalarVariable name="cilium[5].R[14,2,2]" valueReference="1729" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1731 -->
    <ScalarVariable name="cilium[5].R[14,2,3]" valueReference="1730" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1732 -->
    <ScalarVariable name="cilium[5].R[14,3,1]" valueReference="1731" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1733 -->
    <ScalarVariable name="cilium[5].R[14,3,2]" valueReference="1732" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1734 -->
    <ScalarVariable name="cilium[5].R[14,3,3]" valueReference="1733" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1735 -->
    <ScalarVariable name="cilium[5].R[15,1,1]" valueReference="1734" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1736 -->
    <ScalarVariable name="cilium[5].R[15,1,2]" valueReference="1735" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1737 -->
    <ScalarVariable name="cilium[5].R[15,1,3]" valueReference="1736" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1738 -->
    <ScalarVariable name="cilium[5].R[15,2,1]" valueReference="1737" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1739 -->
    <ScalarVariable name="cilium[5].R[15,2,2]" valueReference="1738" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1740 -->
    <ScalarVariable name="cilium[5].R[15,2,3]" valueReference="1739" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1741 -->
    <ScalarVariable name="cilium[5].R[15,3,1]" valueReference="1740" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1742 -->
    <ScalarVariable name="cilium[5].R[15,3,2]" valueReference="1741" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1743 -->
    <ScalarVariable name="cilium[5].R[15,3,3]" valueReference="1742" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1744 -->
    <ScalarVariable name="cilium[5].R[16,1,1]" valueReference="1743" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1745 -->
    <ScalarVariable name="cilium[5].R[16,1,2]" valueReference="1744" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1746 -->
    <ScalarVariable name="cilium[5].R[16,1,3]" valueReference="1745" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1747 -->
    <ScalarVariable name="cilium[5].R[16,2,1]" valueReference="1746" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1748 -->
    <ScalarVariable name="cilium[5].R[16,2,2]" valueReference="1747" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1749 -->
    <ScalarVariable name="cilium[5].R[16,2,3]" valueReference="1748" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1750 -->
    <ScalarVariable name="cilium[5].R[16,3,1]" valueReference="1749" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1751 -->
    <ScalarVariable name="cilium[5].R[16,3,2]" valueReference="1750" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1752 -->
    <ScalarVariable name="cilium[5].R[16,3,3]" valueReference="1751" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1753 -->
    <ScalarVariable name="cilium[5].R[17,1,1]" valueReference="1752" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1754 -->
    <ScalarVariable name="cilium[5].R[17,1,2]" valueReference="1753" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1755 -->
    <ScalarVariable name="cilium[5].R[17,1,3]" valueReference="1754" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1756 -->
    <ScalarVariable name="cilium[5].R[17,2,1]" valueReference="1755" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1757 -->
    <ScalarVariable name="cilium[5].R[17,2,2]" valueReference="1756" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1758 -->
    <ScalarVariable name="cilium[5].R[17,2,3]" valueReference="1757" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1759 -->
    <ScalarVariable name="cilium[5].R[17,3,1]" valueReference="1758" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1760 -->
    <ScalarVariable name="cilium[5].R[17,3,2]" valueReference="1759" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1761 -->
    <ScalarVariable name="cilium[5].R[17,3,3]" valueReference="1760" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1762 -->
    <ScalarVariable name="cilium[5].R[18,1,1]" valueReference="1761" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1763 -->
    <ScalarVariable name="cilium[5].R[18,1,2]" valueReference="1762" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1764 -->
    <ScalarVariable name="cilium[5].R[18,1,3]" valueReference="1763" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1765 -->
    <ScalarVariable name="cilium[5].R[18,2,1]" valueReference="1764" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1766 -->
    <ScalarVariable name="cilium[5].R[18,2,2]" valueReference="1765" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1767 -->
    <ScalarVariable name="cilium[5].R[18,2,3]" valueReference="1766" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1768 -->
    <ScalarVariable name="cilium[5].R[18,3,1]" valueReference="1767" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1769 -->
    <ScalarVariable name="cilium[5].R[18,3,2]" valueReference="1768" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1770 -->
    <ScalarVariable name="cilium[5].R[18,3,3]" valueReference="1769" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1771 -->
    <ScalarVariable name="cilium[5].R[19,1,1]" valueReference="1770" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1772 -->
    <ScalarVariable name="cilium[5].R[19,1,2]" valueReference="1771" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1773 -->
    <ScalarVariable name="cilium[5].R[19,1,3]" valueReference="1772" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1774 -->
    <ScalarVariable name="cilium[5].R[19,2,1]" valueReference="1773" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1775 -->
    <ScalarVariable name="cilium[5].R[19,2,2]" valueReference="1774" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1776 -->
    <ScalarVariable name="cilium[5].R[19,2,3]" valueReference="1775" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1777 -->
    <ScalarVariable name="cilium[5].R[19,3,1]" valueReference="1776" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1778 -->
    <ScalarVariable name="cilium[5].R[19,3,2]" valueReference="1777" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1779 -->
    <ScalarVariable name="cilium[5].R[19,3,3]" valueReference="1778" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1780 -->
    <ScalarVariable name="cilium[5].R[20,1,1]" valueReference="1779" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1781 -->
    <ScalarVariable name="cilium[5].R[20,1,2]" valueReference="1780" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1782 -->
    <ScalarVariable name="cilium[5].R[20,1,3]" valueReference="1781" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1783 -->
    <ScalarVariable name="cilium[5].R[20,2,1]" valueReference="1782" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1784 -->
    <ScalarVariable name="cilium[5].R[20,2,2]" valueReference="1783" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1785 -->
    <ScalarVariable name="cilium[5].R[20,2,3]" valueReference="1784" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1786 -->
    <ScalarVariable name="cilium[5].R[20,3,1]" valueReference="1785" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1787 -->
    <ScalarVariable name="cilium[5].R[20,3,2]" valueReference="1786" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1788 -->
    <ScalarVariable name="cilium[5].R[20,3,3]" valueReference="1787" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1789 -->
    <ScalarVariable name="cilium[5].R[21,1,1]" valueReference="1788" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1790 -->
    <ScalarVariable name="cilium[5].R[21,1,2]" valueReference="1789" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1791 -->
    <ScalarVariable name="cilium[5].R[21,1,3]" valueReference="1790" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1792 -->
    <ScalarVariable name="cilium[5].R[21,2,1]" valueReference="1791" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1793 -->
    <ScalarVariable name="cilium[5].R[21,2,2]" valueReference="1792" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1794 -->
    <ScalarVariable name="cilium[5].R[21,2,3]" valueReference="1793" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1795 -->
    <ScalarVariable name="cilium[5].R[21,3,1]" valueReference="1794" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1796 -->
    <ScalarVariable name="cilium[5].R[21,3,2]" valueReference="1795" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1797 -->
    <ScalarVariable name="cilium[5].R[21,3,3]" valueReference="1796" description="Resistance tensor of the node, R = -dF/dv of cilium 5" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1798 -->
    <ScalarVariable name="cilium[5].r[1,1]" valueReference="1797" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1799 -->
    <ScalarVariable name="cilium[5].r[1,2]" valueReference="1798" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1800 -->
    <ScalarVariable name="cilium[5].r[1,3]" valueReference="1799" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1801 -->
    <ScalarVariable name="cilium[5].r[2,1]" valueReference="1800" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1802 -->
    <ScalarVariable name="cilium[5].r[2,2]" valueReference="1801" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1803 -->
    <ScalarVariable name="cilium[5].r[2,3]" valueReference="1802" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1804 -->
    <ScalarVariable name="cilium[5].r[3,1]" valueReference="1803" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1805 -->
    <ScalarVariable name="cilium[5].r[3,2]" valueReference="1804" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1806 -->
    <ScalarVariable name="cilium[5].r[3,3]" valueReference="1805" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1807 -->
    <ScalarVariable name="cilium[5].r[4,1]" valueReference="1806" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1808 -->
    <ScalarVariable name="cilium[5].r[4,2]" valueReference="1807" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1809 -->
    <ScalarVariable name="cilium[5].r[4,3]" valueReference="1808" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1810 -->
    <ScalarVariable name="cilium[5].r[5,1]" valueReference="1809" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1811 -->
    <ScalarVariable name="cilium[5].r[5,2]" valueReference="1810" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1812 -->
    <ScalarVariable name="cilium[5].r[5,3]" valueReference="1811" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1813 -->
    <ScalarVariable name="cilium[5].r[6,1]" valueReference="1812" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1814 -->
    <ScalarVariable name="cilium[5].r[6,2]" valueReference="1813" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1815 -->
    <ScalarVariable name="cilium[5].r[6,3]" valueReference="1814" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1816 -->
    <ScalarVariable name="cilium[5].r[7,1]" valueReference="1815" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1817 -->
    <ScalarVariable name="cilium[5].r[7,2]" valueReference="1816" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1818 -->
    <ScalarVariable name="cilium[5].r[7,3]" valueReference="1817" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1819 -->
    <ScalarVariable name="cilium[5].r[8,1]" valueReference="1818" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1820 -->
    <ScalarVariable name="cilium[5].r[8,2]" valueReference="1819" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1821 -->
    <ScalarVariable name="cilium[5].r[8,3]" valueReference="1820" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1822 -->
    <ScalarVariable name="cilium[5].r[9,1]" valueReference="1821" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1823 -->
    <ScalarVariable name="cilium[5].r[9,2]" valueReference="1822" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1824 -->
    <ScalarVariable name="cilium[5].r[9,3]" valueReference="1823" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1825 -->
    <ScalarVariable name="cilium[5].r[10,1]" valueReference="1824" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1826 -->
    <ScalarVariable name="cilium[5].r[10,2]" valueReference="1825" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1827 -->
    <ScalarVariable name="cilium[5].r[10,3]" valueReference="1826" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1828 -->
    <ScalarVariable name="cilium[5].r[11,1]" valueReference="1827" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1829 -->
    <ScalarVariable name="cilium[5].r[11,2]" valueReference="1828" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1830 -->
    <ScalarVariable name="cilium[5].r[11,3]" valueReference="1829" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1831 -->
    <ScalarVariable name="cilium[5].r[12,1]" valueReference="1830" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1832 -->
    <ScalarVariable name="cilium[5].r[12,2]" valueReference="1831" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1833 -->
    <ScalarVariable name="cilium[5].r[12,3]" valueReference="1832" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1834 -->
    <ScalarVariable name="cilium[5].r[13,1]" valueReference="1833" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1835 -->
    <ScalarVariable name="cilium[5].r[13,2]" valueReference="1834" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1836 -->
    <ScalarVariable name="cilium[5].r[13,3]" valueReference="1835" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1837 -->
    <ScalarVariable name="cilium[5].r[14,1]" valueReference="1836" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1838 -->
    <ScalarVariable name="cilium[5].r[14,2]" valueReference="1837" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1839 -->
    <ScalarVariable name="cilium[5].r[14,3]" valueReference="1838" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1840 -->
    <ScalarVariable name="cilium[5].r[15,1]" valueReference="1839" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1841 -->
    <ScalarVariable name="cilium[5].r[15,2]" valueReference="1840" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1842 -->
    <ScalarVariable name="cilium[5].r[15,3]" valueReference="1841" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1843 -->
    <ScalarVariable name="cilium[5].r[16,1]" valueReference="1842" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1844 -->
    <ScalarVariable name="cilium[5].r[16,2]" valueReference="1843" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1845 -->
    <ScalarVariable name="cilium[5].r[16,3]" valueReference="1844" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1846 -->
    <ScalarVariable name="cilium[5].r[17,1]" valueReference="1845" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1847 -->
    <ScalarVariable name="cilium[5].r[17,2]" valueReference="1846" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1848 -->
    <ScalarVariable name="cilium[5].r[17,3]" valueReference="1847" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1849 -->
    <ScalarVariable name="cilium[5].r[18,1]" valueReference="1848" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1850 -->
    <ScalarVariable name="cilium[5].r[18,2]" valueReference="1849" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1851 -->
    <ScalarVariable name="cilium[5].r[18,3]" valueReference="1850" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1852 -->
    <ScalarVariable name="cilium[5].r[19,1]" valueReference="1851" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1853 -->
    <ScalarVariable name="cilium[5].r[19,2]" valueReference="1852" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1854 -->
    <ScalarVariable name="cilium[5].r[19,3]" valueReference="1853" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1855 -->
    <ScalarVariable name="cilium[5].r[20,1]" valueReference="1854" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1856 -->
    <ScalarVariable name="cilium[5].r[20,2]" valueReference="1855" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1857 -->
    <ScalarVariable name="cilium[5].r[20,3]" valueReference="1856" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1858 -->
    <ScalarVariable name="cilium[5].r[21,1]" valueReference="1857" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1859 -->
    <ScalarVariable name="cilium[5].r[21,2]" valueReference="1858" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1860 -->
    <ScalarVariable name="cilium[5].r[21,3]" valueReference="1859" description="Node position of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 1861 -->
    <ScalarVariable name="cilium[5].v[1,1]" valueReference="1860" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1862 -->
    <ScalarVariable name="cilium[5].v[1,2]" valueReference="1861" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1863 -->
    <ScalarVariable name="cilium[5].v[1,3]" valueReference="1862" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1864 -->
    <ScalarVariable name="cilium[5].v[2,1]" valueReference="1863" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1865 -->
    <ScalarVariable name="cilium[5].v[2,2]" valueReference="1864" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1866 -->
    <ScalarVariable name="cilium[5].v[2,3]" valueReference="1865" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1867 -->
    <ScalarVariable name="cilium[5].v[3,1]" valueReference="1866" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1868 -->
    <ScalarVariable name="cilium[5].v[3,2]" valueReference="1867" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1869 -->
    <ScalarVariable name="cilium[5].v[3,3]" valueReference="1868" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1870 -->
    <ScalarVariable name="cilium[5].v[4,1]" valueReference="1869" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1871 -->
    <ScalarVariable name="cilium[5].v[4,2]" valueReference="1870" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1872 -->
    <ScalarVariable name="cilium[5].v[4,3]" valueReference="1871" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1873 -->
    <ScalarVariable name="cilium[5].v[5,1]" valueReference="1872" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1874 -->
    <ScalarVariable name="cilium[5].v[5,2]" valueReference="1873" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1875 -->
    <ScalarVariable name="cilium[5].v[5,3]" valueReference="1874" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1876 -->
    <ScalarVariable name="cilium[5].v[6,1]" valueReference="1875" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1877 -->
    <ScalarVariable name="cilium[5].v[6,2]" valueReference="1876" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1878 -->
    <ScalarVariable name="cilium[5].v[6,3]" valueReference="1877" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1879 -->
    <ScalarVariable name="cilium[5].v[7,1]" valueReference="1878" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1880 -->
    <ScalarVariable name="cilium[5].v[7,2]" valueReference="1879" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1881 -->
    <ScalarVariable name="cilium[5].v[7,3]" valueReference="1880" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1882 -->
    <ScalarVariable name="cilium[5].v[8,1]" valueReference="1881" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1883 -->
    <ScalarVariable name="cilium[5].v[8,2]" valueReference="1882" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1884 -->
    <ScalarVariable name="cilium[5].v[8,3]" valueReference="1883" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1885 -->
    <ScalarVariable name="cilium[5].v[9,1]" valueReference="1884" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1886 -->
    <ScalarVariable name="cilium[5].v[9,2]" valueReference="1885" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1887 -->
    <ScalarVariable name="cilium[5].v[9,3]" valueReference="1886" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1888 -->
    <ScalarVariable name="cilium[5].v[10,1]" valueReference="1887" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1889 -->
    <ScalarVariable name="cilium[5].v[10,2]" valueReference="1888" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1890 -->
    <ScalarVariable name="cilium[5].v[10,3]" valueReference="1889" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1891 -->
    <ScalarVariable name="cilium[5].v[11,1]" valueReference="1890" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1892 -->
    <ScalarVariable name="cilium[5].v[11,2]" valueReference="1891" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1893 -->
    <ScalarVariable name="cilium[5].v[11,3]" valueReference="1892" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1894 -->
    <ScalarVariable name="cilium[5].v[12,1]" valueReference="1893" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1895 -->
    <ScalarVariable name="cilium[5].v[12,2]" valueReference="1894" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1896 -->
    <ScalarVariable name="cilium[5].v[12,3]" valueReference="1895" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1897 -->
    <ScalarVariable name="cilium[5].v[13,1]" valueReference="1896" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1898 -->
    <ScalarVariable name="cilium[5].v[13,2]" valueReference="1897" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1899 -->
    <ScalarVariable name="cilium[5].v[13,3]" valueReference="1898" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1900 -->
    <ScalarVariable name="cilium[5].v[14,1]" valueReference="1899" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1901 -->
    <ScalarVariable name="cilium[5].v[14,2]" valueReference="1900" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1902 -->
    <ScalarVariable name="cilium[5].v[14,3]" valueReference="1901" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1903 -->
    <ScalarVariable name="cilium[5].v[15,1]" valueReference="1902" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1904 -->
    <ScalarVariable name="cilium[5].v[15,2]" valueReference="1903" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1905 -->
    <ScalarVariable name="cilium[5].v[15,3]" valueReference="1904" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1906 -->
    <ScalarVariable name="cilium[5].v[16,1]" valueReference="1905" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1907 -->
    <ScalarVariable name="cilium[5].v[16,2]" valueReference="1906" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1908 -->
    <ScalarVariable name="cilium[5].v[16,3]" valueReference="1907" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1909 -->
    <ScalarVariable name="cilium[5].v[17,1]" valueReference="1908" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1910 -->
    <ScalarVariable name="cilium[5].v[17,2]" valueReference="1909" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1911 -->
    <ScalarVariable name="cilium[5].v[17,3]" valueReference="1910" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1912 -->
    <ScalarVariable name="cilium[5].v[18,1]" valueReference="1911" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1913 -->
    <ScalarVariable name="cilium[5].v[18,2]" valueReference="1912" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1914 -->
    <ScalarVariable name="cilium[5].v[18,3]" valueReference="1913" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1915 -->
    <ScalarVariable name="cilium[5].v[19,1]" valueReference="1914" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1916 -->
    <ScalarVariable name="cilium[5].v[19,2]" valueReference="1915" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1917 -->
    <ScalarVariable name="cilium[5].v[19,3]" valueReference="1916" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1918 -->
    <ScalarVariable name="cilium[5].v[20,1]" valueReference="1917" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1919 -->
    <ScalarVariable name="cilium[5].v[20,2]" valueReference="1918" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1920 -->
    <ScalarVariable name="cilium[5].v[20,3]" valueReference="1919" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1921 -->
    <ScalarVariable name="cilium[5].v[21,1]" valueReference="1920" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1922 -->
    <ScalarVariable name="cilium[5].v[21,2]" valueReference="1921" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1923 -->
    <ScalarVariable name="cilium[5].v[21,3]" valueReference="1922" description="Node velocity of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 1924 -->
    <ScalarVariable name="cilium[5].phase" valueReference="1923" description="Beat phase omega t - phi, unwrapped of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 1925 -->
    <ScalarVariable name="cilium[5].power" valueReference="1924" description="Mechanical power of the active forcing of cilium 5" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 1926 -->
    <ScalarVariable name="cilium[6].base[1]" valueReference="1925" description="Base position on the epithelium (x = 0) of cilium 6" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 1927 -->
    <ScalarVariable name="cilium[6].base[2]" valueReference="1926" description="Base position on the epithelium (x = 0) of cilium 6" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="9.999999999999999e-6"/></ScalarVariable>
    <!-- index 1928 -->
    <ScalarVariable name="cilium[6].base[3]" valueReference="1927" description="Base position on the epithelium (x = 0) of cilium 6" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 1929 -->
    <ScalarVariable name="cilium[6].phi" valueReference="1928" description="Phase phi of the active forcing, eq. (12) of cilium 6" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="3.9269908169872414"/></ScalarVariable>
    <!-- index 1930 -->
    <ScalarVariable name="cilium[6].theta0" valueReference="1929" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 6" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 1931 -->
    <ScalarVariable name="cilium[6].Frest[1,1]" valueReference="1930" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1932 -->
    <ScalarVariable name="cilium[6].Frest[1,2]" valueReference="1931" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1933 -->
    <ScalarVariable name="cilium[6].Frest[1,3]" valueReference="1932" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1934 -->
    <ScalarVariable name="cilium[6].Frest[2,1]" valueReference="1933" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1935 -->
    <ScalarVariable name="cilium[6].Frest[2,2]" valueReference="1934" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1936 -->
    <ScalarVariable name="cilium[6].Frest[2,3]" valueReference="1935" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1937 -->
    <ScalarVariable name="cilium[6].Frest[3,1]" valueReference="1936" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1938 -->
    <ScalarVariable name="cilium[6].Frest[3,2]" valueReference="1937" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1939 -->
    <ScalarVariable name="cilium[6].Frest[3,3]" valueReference="1938" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1940 -->
    <ScalarVariable name="cilium[6].Frest[4,1]" valueReference="1939" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1941 -->
    <ScalarVariable name="cilium[6].Frest[4,2]" valueReference="1940" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1942 -->
    <ScalarVariable name="cilium[6].Frest[4,3]" valueReference="1941" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1943 -->
    <ScalarVariable name="cilium[6].Frest[5,1]" valueReference="1942" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1944 -->
    <ScalarVariable name="cilium[6].Frest[5,2]" valueReference="1943" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1945 -->
    <ScalarVariable name="cilium[6].Frest[5,3]" valueReference="1944" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1946 -->
    <ScalarVariable name="cilium[6].Frest[6,1]" valueReference="1945" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1947 -->
    <ScalarVariable name="cilium[6].Frest[6,2]" valueReference="1946" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1948 -->
    <ScalarVariable name="cilium[6].Frest[6,3]" valueReference="1947" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1949 -->
    <ScalarVariable name="cilium[6].Frest[7,1]" valueReference="1948" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1950 -->
    <ScalarVariable name="cilium[6].Frest[7,2]" valueReference="1949" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1951 -->
    <ScalarVariable name="cilium[6].Frest[7,3]" valueReference="1950" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1952 -->
    <ScalarVariable name="cilium[6].Frest[8,1]" valueReference="1951" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1953 -->
    <ScalarVariable name="cilium[6].Frest[8,2]" valueReference="1952" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1954 -->
    <ScalarVariable name="cilium[6].Frest[8,3]" valueReference="1953" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1955 -->
    <ScalarVariable name="cilium[6].Frest[9,1]" valueReference="1954" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1956 -->
    <ScalarVariable name="cilium[6].Frest[9,2]" valueReference="1955" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1957 -->
    <ScalarVariable name="cilium[6].Frest[9,3]" valueReference="1956" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1958 -->
    <ScalarVariable name="cilium[6].Frest[10,1]" valueReference="1957" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1959 -->
    <ScalarVariable name="cilium[6].Frest[10,2]" valueReference="1958" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1960 -->
    <ScalarVariable name="cilium[6].Frest[10,3]" valueReference="1959" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1961 -->
    <ScalarVariable name="cilium[6].Frest[11,1]" valueReference="1960" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1962 -->
    <ScalarVariable name="cilium[6].Frest[11,2]" valueReference="1961" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1963 -->
    <ScalarVariable name="cilium[6].Frest[11,3]" valueReference="1962" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1964 -->
    <ScalarVariable name="cilium[6].Frest[12,1]" valueReference="1963" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1965 -->
    <ScalarVariable name="cilium[6].Frest[12,2]" valueReference="1964" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1966 -->
    <ScalarVariable name="cilium[6].Frest[12,3]" valueReference="1965" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1967 -->
    <ScalarVariable name="cilium[6].Frest[13,1]" valueReference="1966" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1968 -->
    <ScalarVariable name="cilium[6].Frest[13,2]" valueReference="1967" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1969 -->
    <ScalarVariable name="cilium[6].Frest[13,3]" valueReference="1968" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1970 -->
    <ScalarVariable name="cilium[6].Frest[14,1]" valueReference="1969" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1971 -->
    <ScalarVariable name="cilium[6].Frest[14,2]" valueReference="1970" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1972 -->
    <ScalarVariable name="cilium[6].Frest[14,3]" valueReference="1971" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1973 -->
    <ScalarVariable name="cilium[6].Frest[15,1]" valueReference="1972" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1974 -->
    <ScalarVariable name="cilium[6].Frest[15,2]" valueReference="1973" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1975 -->
    <ScalarVariable name="cilium[6].Frest[15,3]" valueReference="1974" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1976 -->
    <ScalarVariable name="cilium[6].Frest[16,1]" valueReference="1975" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1977 -->
    <ScalarVariable name="cilium[6].Frest[16,2]" valueReference="1976" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1978 -->
    <ScalarVariable name="cilium[6].Frest[16,3]" valueReference="1977" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1979 -->
    <ScalarVariable name="cilium[6].Frest[17,1]" valueReference="1978" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1980 -->
    <ScalarVariable name="cilium[6].Frest[17,2]" valueReference="1979" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1981 -->
    <ScalarVariable name="cilium[6].Frest[17,3]" valueReference="1980" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1982 -->
    <ScalarVariable name="cilium[6].Frest[18,1]" valueReference="1981" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1983 -->
    <ScalarVariable name="cilium[6].Frest[18,2]" valueReference="1982" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1984 -->
    <ScalarVariable name="cilium[6].Frest[18,3]" valueReference="1983" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1985 -->
    <ScalarVariable name="cilium[6].Frest[19,1]" valueReference="1984" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1986 -->
    <ScalarVariable name="cilium[6].Frest[19,2]" valueReference="1985" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1987 -->
    <ScalarVariable name="cilium[6].Frest[19,3]" valueReference="1986" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1988 -->
    <ScalarVariable name="cilium[6].Frest[20,1]" valueReference="1987" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1989 -->
    <ScalarVariable name="cilium[6].Frest[20,2]" valueReference="1988" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1990 -->
    <ScalarVariable name="cilium[6].Frest[20,3]" valueReference="1989" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1991 -->
    <ScalarVariable name="cilium[6].Frest[21,1]" valueReference="1990" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1992 -->
    <ScalarVariable name="cilium[6].Frest[21,2]" valueReference="1991" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1993 -->
    <ScalarVariable name="cilium[6].Frest[21,3]" valueReference="1992" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 6" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 1994 -->
    <ScalarVariable name="cilium[6].R[1,1,1]" valueReference="1993" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1995 -->
    <ScalarVariable name="cilium[6].R[1,1,2]" valueReference="1994" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1996 -->
    <ScalarVariable name="cilium[6].R[1,1,3]" valueReference="1995" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1997 -->
    <ScalarVariable name="cilium[6].R[1,2,1]" valueReference="1996" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1998 -->
    <ScalarVariable name="cilium[6].R[1,2,2]" valueReference="1997" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 1999 -->
    <ScalarVariable name="cilium[6].R[1,2,3]" valueReference="1998" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2000 -->
    <ScalarVariable name="cilium[6].R[1,3,1]" valueReference="1999" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2001 -->
    <ScalarVariable name="cilium[6].R[1,3,2]" valueReference="2000" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2002 -->
    <ScalarVariable name="cilium[6].R[1,3,3]" valueReference="2001" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2003 -->
    <ScalarVariable name="cilium[6].R[2,1,1]" valueReference="2002" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2004 -->
    <ScalarVariable name="cilium[6].R[2,1,2]" valueReference="2003" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2005 -->
    <ScalarVariable name="cilium[6].R[2,1,3]" valueReference="2004" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2006 -->
    <ScalarVariable name="cilium[6].R[2,2,1]" valueReference="2005" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2007 -->
    <ScalarVariable name="cilium[6].R[2,2,2]" valueReference="2006" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2008 -->
    <ScalarVariable name="cilium[6].R[2,2,3]" valueReference="2007" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2009 -->
    <ScalarVariable name="cilium[6].R[2,3,1]" valueReference="2008" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2010 -->
    <ScalarVariable name="cilium[6].R[2,3,2]" valueReference="2009" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2011 -->
    <ScalarVariable name="cilium[6].R[2,3,3]" valueReference="2010" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2012 -->
    <ScalarVariable name="cilium[6].R[3,1,1]" valueReference="2011" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2013 -->
    <ScalarVariable name="cilium[6].R[3,1,2]" valueReference="2012" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2014 -->
    <ScalarVariable name="cilium[6].R[3,1,3]" valueReference="2013" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2015 -->
    <ScalarVariable name="cilium[6].R[3,2,1]" valueReference="2014" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2016 -->
    <ScalarVariable name="cilium[6].R[3,2,2]" valueReference="2015" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2017 -->
    <ScalarVariable name="cilium[6].R[3,2,3]" valueReference="2016" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2018 -->
    <ScalarVariable name="cilium[6].R[3,3,1]" valueReference="2017" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2019 -->
    <ScalarVariable name="cilium[6].R[3,3,2]" valueReference="2018" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2020 -->
    <ScalarVariable name="cilium[6].R[3,3,3]" valueReference="2019" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2021 -->
    <ScalarVariable name="cilium[6].R[4,1,1]" valueReference="2020" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2022 -->
    <ScalarVariable name="cilium[6].R[4,1,2]" valueReference="2021" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2023 -->
    <ScalarVariable name="cilium[6].R[4,1,3]" valueReference="2022" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2024 -->
    <ScalarVariable name="cilium[6].R[4,2,1]" valueReference="2023" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2025 -->
    <ScalarVariable name="cilium[6].R[4,2,2]" valueReference="2024" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2026 -->
    <ScalarVariable name="cilium[6].R[4,2,3]" valueReference="2025" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2027 -->
    <ScalarVariable name="cilium[6].R[4,3,1]" valueReference="2026" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2028 -->
    <ScalarVariable name="cilium[6].R[4,3,2]" valueReference="2027" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2029 -->
    <ScalarVariable name="cilium[6].R[4,3,3]" valueReference="2028" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2030 -->
    <ScalarVariable name="cilium[6].R[5,1,1]" valueReference="2029" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2031 -->
    <ScalarVariable name="cilium[6].R[5,1,2]" valueReference="2030" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2032 -->
    <ScalarVariable name="cilium[6].R[5,1,3]" valueReference="2031" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2033 -->
    <ScalarVariable name="cilium[6].R[5,2,1]" valueReference="2032" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2034 -->
    <ScalarVariable name="cilium[6].R[5,2,2]" valueReference="2033" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2035 -->
    <ScalarVariable name="cilium[6].R[5,2,3]" valueReference="2034" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2036 -->
    <ScalarVariable name="cilium[6].R[5,3,1]" valueReference="2035" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2037 -->
    <ScalarVariable name="cilium[6].R[5,3,2]" valueReference="2036" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2038 -->
    <ScalarVariable name="cilium[6].R[5,3,3]" valueReference="2037" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2039 -->
    <ScalarVariable name="cilium[6].R[6,1,1]" valueReference="2038" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2040 -->
    <ScalarVariable name="cilium[6].R[6,1,2]" valueReference="2039" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2041 -->
    <ScalarVariable name="cilium[6].R[6,1,3]" valueReference="2040" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2042 -->
    <ScalarVariable name="cilium[6].R[6,2,1]" valueReference="2041" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2043 -->
    <ScalarVariable name="cilium[6].R[6,2,2]" valueReference="2042" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2044 -->
    <ScalarVariable name="cilium[6].R[6,2,3]" valueReference="2043" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2045 -->
    <ScalarVariable name="cilium[6].R[6,3,1]" valueReference="2044" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2046 -->
    <ScalarVariable name="cilium[6].R[6,3,2]" valueReference="2045" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2047 -->
    <ScalarVariable name="cilium[6].R[6,3,3]" valueReference="2046" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2048 -->
    <ScalarVariable name="cilium[6].R[7,1,1]" valueReference="2047" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2049 -->
    <ScalarVariable name="cilium[6].R[7,1,2]" valueReference="2048" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2050 -->
    <ScalarVariable name="cilium[6].R[7,1,3]" valueReference="2049" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2051 -->
    <ScalarVariable name="cilium[6].R[7,2,1]" valueReference="2050" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2052 -->
    <ScalarVariable name="cilium[6].R[7,2,2]" valueReference="2051" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2053 -->
    <ScalarVariable name="cilium[6].R[7,2,3]" valueReference="2052" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2054 -->
    <ScalarVariable name="cilium[6].R[7,3,1]" valueReference="2053" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2055 -->
    <ScalarVariable name="cilium[6].R[7,3,2]" valueReference="2054" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2056 -->
    <ScalarVariable name="cilium[6].R[7,3,3]" valueReference="2055" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2057 -->
    <ScalarVariable name="cilium[6].R[8,1,1]" valueReference="2056" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2058 -->
    <ScalarVariable name="cilium[6].R[8,1,2]" valueReference="2057" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2059 -->
    <ScalarVariable name="cilium[6].R[8,1,3]" valueReference="2058" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2060 -->
    <ScalarVariable name="cilium[6].R[8,2,1]" valueReference="2059" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2061 -->
    <ScalarVariable name="cilium[6].R[8,2,2]" valueReference="2060" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2062 -->
    <ScalarVariable name="cilium[6].R[8,2,3]" valueReference="2061" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2063 -->
    <ScalarVariable name="cilium[6].R[8,3,1]" valueReference="2062" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2064 -->
    <ScalarVariable name="cilium[6].R[8,3,2]" valueReference="2063" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2065 -->
    <ScalarVariable name="cilium[6].R[8,3,3]" valueReference="2064" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2066 -->
    <ScalarVariable name="cilium[6].R[9,1,1]" valueReference="2065" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2067 -->
    <ScalarVariable name="cilium[6].R[9,1,2]" valueReference="2066" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2068 -->
    <ScalarVariable name="cilium[6].R[9,1,3]" valueReference="2067" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2069 -->
    <ScalarVariable name="cilium[6].R[9,2,1]" valueReference="2068" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2070 -->
    <ScalarVariable name="cilium[6].R[9,2,2]" valueReference="2069" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2071 -->
    <ScalarVariable name="cilium[6].R[9,2,3]" valueReference="2070" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2072 -->
    <ScalarVariable name="cilium[6].R[9,3,1]" valueReference="2071" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2073 -->
    <ScalarVariable name="cilium[6].R[9,3,2]" valueReference="2072" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2074 -->
    <ScalarVariable name="cilium[6].R[9,3,3]" valueReference="2073" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2075 -->
    <ScalarVariable name="cilium[6].R[10,1,1]" valueReference="2074" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2076 -->
    <ScalarVariable name="cilium[6].R[10,1,2]" valueReference="2075" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2077 -->
    <ScalarVariable name="cilium[6].R[10,1,3]" valueReference="2076" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2078 -->
    <ScalarVariable name="cilium[6].R[10,2,1]" valueReference="2077" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2079 -->
    <ScalarVariable name="cilium[6].R[10,2,2]" valueReference="2078" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2080 -->
    <ScalarVariable name="cilium[6].R[10,2,3]" valueReference="2079" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2081 -->
    <ScalarVariable name="cilium[6].R[10,3,1]" valueReference="2080" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2082 -->
    <ScalarVariable name="cilium[6].R[10,3,2]" valueReference="2081" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2083 -->
    <ScalarVariable name="cilium[6].R[10,3,3]" valueReference="2082" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2084 -->
    <ScalarVariable name="cilium[6].R[11,1,1]" valueReference="2083" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2085 -->
    <ScalarVariable name="cilium[6].R[11,1,2]" valueReference="2084" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2086 -->
    <ScalarVariable name="cilium[6].R[11,1,3]" valueReference="2085" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2087 -->
    <ScalarVariable name="cilium[6].R[11,2,1]" valueReference="2086" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2088 -->
    <ScalarVariable name="cilium[6].R[11,2,2]" valueReference="2087" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2089 -->
    <ScalarVariable name="cilium[6].R[11,2,3]" valueReference="2088" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2090 -->
    <ScalarVariable name="cilium[6].R[11,3,1]" valueReference="2089" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2091 -->
    <ScalarVariable name="cilium[6].R[11,3,2]" valueReference="2090" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2092 -->
    <ScalarVariable name="cilium[6].R[11,3,3]" valueReference="2091" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2093 -->
    <ScalarVariable name="cilium[6].R[12,1,1]" valueReference="2092" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2094 -->
    <ScalarVariable name="cilium[6].R[12,1,2]" valueReference="2093" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2095 -->
    <ScalarVariable name="cilium[6].R[12,1,3]" valueReference="2094" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2096 -->
    <ScalarVariable name="cilium[6].R[12,2,1]" valueReference="2095" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2097 -->
    <ScalarVariable name="cilium[6].R[12,2,2]" valueReference="2096" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2098 -->
    <ScalarVariable name="cilium[6].R[12,2,3]" valueReference="2097" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2099 -->
    <ScalarVariable name="cilium[6].R[12,3,1]" valueReference="2098" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2100 -->
    <ScalarVariable name="cilium[6].R[12,3,2]" valueReference="2099" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2101 -->
    <ScalarVariable name="cilium[6].R[12,3,3]" valueReference="2100" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2102 -->
    <ScalarVariable name="cilium[6].R[13,1,1]" valueReference="2101" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2103 -->
    <ScalarVariable name="cilium[6].R[13,1,2]" valueReference="2102" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2104 -->
    <ScalarVariable name="cilium[6].R[13,1,3]" valueReference="2103" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2105 -->
    <ScalarVariable name="cilium[6].R[13,2,1]" valueReference="2104" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2106 -->
    <ScalarVariable name="cilium[6].R[13,2,2]" valueReference="2105" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2107 -->
    <ScalarVariable name="cilium[6].R[13,2,3]" valueReference="2106" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2108 -->
    <ScalarVariable name="cilium[6].R[13,3,1]" valueReference="2107" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2109 -->
    <ScalarVariable name="cilium[6].R[13,3,2]" valueReference="2108" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2110 -->
    <ScalarVariable name="cilium[6].R[13,3,3]" valueReference="2109" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2111 -->
    <ScalarVariable name="cilium[6].R[14,1,1]" valueReference="2110" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2112 -->
    <ScalarVariable name="cilium[6].R[14,1,2]" valueReference="2111" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2113 -->
    <ScalarVariable name="cilium[6].R[14,1,3]" valueReference="2112" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2114 -->
    <ScalarVariable name="cilium[6].R[14,2,1]" valueReference="2113" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2115 -->
    <ScalarVariable name="cilium[6].R[14,2,2]" valueReference="2114" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2116 -->
    <ScalarVariable name="cilium[6].R[14,2,3]" valueReference="2115" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2117 -->
    <ScalarVariable name="cilium[6].R[14,3,1]" valueReference="2116" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2118 -->
    <ScalarVariable name="cilium[6].R[14,3,2]" valueReference="2117" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2119 -->
    <ScalarVariable name="cilium[6].R[14,3,3]" valueReference="2118" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2120 -->
    <ScalarVariable name="cilium[6].R[15,1,1]" valueReference="2119" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2121 -->
    <ScalarVariable name="cilium[6].R[15,1,2]" valueReference="2120" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2122 -->
    <ScalarVariable name="cilium[6].R[15,1,3]" valueReference="2121" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2123 -->
    <ScalarVariable name="cilium[6].R[15,2,1]" valueReference="2122" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2124 -->
    <ScalarVariable name="cilium[6].R[15,2,2]" valueReference="2123" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2125 -->
    <ScalarVariable name="cilium[6].R[15,2,3]" valueReference="2124" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2126 -->
    <ScalarVariable name="cilium[6].R[15,3,1]" valueReference="2125" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2127 -->
    <ScalarVariable name="cilium[6].R[15,3,2]" valueReference="2126" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2128 -->
    <ScalarVariable name="cilium[6].R[15,3,3]" valueReference="2127" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2129 -->
    <ScalarVariable name="cilium[6].R[16,1,1]" valueReference="2128" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2130 -->
    <ScalarVariable name="cilium[6].R[16,1,2]" valueReference="2129" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2131 -->
    <ScalarVariable name="cilium[6].R[16,1,3]" valueReference="2130" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2132 -->
    <ScalarVariable name="cilium[6].R[16,2,1]" valueReference="2131" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2133 -->
    <ScalarVariable name="cilium[6].R[16,2,2]" valueReference="2132" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2134 -->
    <ScalarVariable name="cilium[6].R[16,2,3]" valueReference="2133" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2135 -->
    <ScalarVariable name="cilium[6].R[16,3,1]" valueReference="2134" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2136 -->
    <ScalarVariable name="cilium[6].R[16,3,2]" valueReference="2135" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2137 -->
    <ScalarVariable name="cilium[6].R[16,3,3]" valueReference="2136" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2138 -->
    <ScalarVariable name="cilium[6].R[17,1,1]" valueReference="2137" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2139 -->
    <ScalarVariable name="cilium[6].R[17,1,2]" valueReference="2138" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2140 -->
    <ScalarVariable name="cilium[6].R[17,1,3]" valueReference="2139" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2141 -->
    <ScalarVariable name="cilium[6].R[17,2,1]" valueReference="2140" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2142 -->
    <ScalarVariable name="cilium[6].R[17,2,2]" valueReference="2141" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2143 -->
    <ScalarVariable name="cilium[6].R[17,2,3]" valueReference="2142" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2144 -->
    <ScalarVariable name="cilium[6].R[17,3,1]" valueReference="2143" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2145 -->
    <ScalarVariable name="cilium[6].R[17,3,2]" valueReference="2144" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2146 -->
    <ScalarVariable name="cilium[6].R[17,3,3]" valueReference="2145" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2147 -->
    <ScalarVariable name="cilium[6].R[18,1,1]" valueReference="2146" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2148 -->
    <ScalarVariable name="cilium[6].R[18,1,2]" valueReference="2147" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2149 -->
    <ScalarVariable name="cilium[6].R[18,1,3]" valueReference="2148" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2150 -->
    <ScalarVariable name="cilium[6].R[18,2,1]" valueReference="2149" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2151 -->
    <ScalarVariable name="cilium[6].R[18,2,2]" valueReference="2150" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2152 -->
    <ScalarVariable name="cilium[6].R[18,2,3]" valueReference="2151" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2153 -->
    <ScalarVariable name="cilium[6].R[18,3,1]" valueReference="2152" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2154 -->
    <ScalarVariable name="cilium[6].R[18,3,2]" valueReference="2153" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2155 -->
    <ScalarVariable name="cilium[6].R[18,3,3]" valueReference="2154" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2156 -->
    <ScalarVariable name="cilium[6].R[19,1,1]" valueReference="2155" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2157 -->
    <ScalarVariable name="cilium[6].R[19,1,2]" valueReference="2156" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2158 -->
    <ScalarVariable name="cilium[6].R[19,1,3]" valueReference="2157" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2159 -->
    <ScalarVariable name="cilium[6].R[19,2,1]" valueReference="2158" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2160 -->
    <ScalarVariable name="cilium[6].R[19,2,2]" valueReference="2159" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2161 -->
    <ScalarVariable name="cilium[6].R[19,2,3]" valueReference="2160" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2162 -->
    <ScalarVariable name="cilium[6].R[19,3,1]" valueReference="2161" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2163 -->
    <ScalarVariable name="cilium[6].R[19,3,2]" valueReference="2162" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2164 -->
    <ScalarVariable name="cilium[6].R[19,3,3]" valueReference="2163" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2165 -->
    <ScalarVariable name="cilium[6].R[20,1,1]" valueReference="2164" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2166 -->
    <ScalarVariable name="cilium[6].R[20,1,2]" valueReference="2165" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2167 -->
    <ScalarVariable name="cilium[6].R[20,1,3]" valueReference="2166" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2168 -->
    <ScalarVariable name="cilium[6].R[20,2,1]" valueReference="2167" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2169 -->
    <ScalarVariable name="cilium[6].R[20,2,2]" valueReference="2168" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2170 -->
    <ScalarVariable name="cilium[6].R[20,2,3]" valueReference="2169" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2171 -->
    <ScalarVariable name="cilium[6].R[20,3,1]" valueReference="2170" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2172 -->
    <ScalarVariable name="cilium[6].R[20,3,2]" valueReference="2171" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2173 -->
    <ScalarVariable name="cilium[6].R[20,3,3]" valueReference="2172" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2174 -->
    <ScalarVariable name="cilium[6].R[21,1,1]" valueReference="2173" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2175 -->
    <ScalarVariable name="cilium[6].R[21,1,2]" valueReference="2174" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2176 -->
    <ScalarVariable name="cilium[6].R[21,1,3]" valueReference="2175" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2177 -->
    <ScalarVariable name="cilium[6].R[21,2,1]" valueReference="2176" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2178 -->
    <ScalarVariable name="cilium[6].R[21,2,2]" valueReference="2177" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2179 -->
    <ScalarVariable name="cilium[6].R[21,2,3]" valueReference="2178" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2180 -->
    <ScalarVariable name="cilium[6].R[21,3,1]" valueReference="2179" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2181 -->
    <ScalarVariable name="cilium[6].R[21,3,2]" valueReference="2180" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2182 -->
    <ScalarVariable name="cilium[6].R[21,3,3]" valueReference="2181" description="Resistance tensor of the node, R = -dF/dv of cilium 6" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2183 -->
    <ScalarVariable name="cilium[6].r[1,1]" valueReference="2182" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2184 -->
    <ScalarVariable name="cilium[6].r[1,2]" valueReference="2183" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2185 -->
    <ScalarVariable name="cilium[6].r[1,3]" valueReference="2184" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2186 -->
    <ScalarVariable name="cilium[6].r[2,1]" valueReference="2185" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2187 -->
    <ScalarVariable name="cilium[6].r[2,2]" valueReference="2186" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2188 -->
    <ScalarVariable name="cilium[6].r[2,3]" valueReference="2187" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2189 -->
    <ScalarVariable name="cilium[6].r[3,1]" valueReference="2188" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2190 -->
    <ScalarVariable name="cilium[6].r[3,2]" valueReference="2189" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2191 -->
    <ScalarVariable name="cilium[6].r[3,3]" valueReference="2190" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2192 -->
    <ScalarVariable name="cilium[6].r[4,1]" valueReference="2191" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2193 -->
    <ScalarVariable name="cilium[6].r[4,2]" valueReference="2192" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2194 -->
    <ScalarVariable name="cilium[6].r[4,3]" valueReference="2193" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2195 -->
    <ScalarVariable name="cilium[6].r[5,1]" valueReference="2194" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2196 -->
    <ScalarVariable name="cilium[6].r[5,2]" valueReference="2195" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2197 -->
    <ScalarVariable name="cilium[6].r[5,3]" valueReference="2196" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2198 -->
    <ScalarVariable name="cilium[6].r[6,1]" valueReference="2197" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2199 -->
    <ScalarVariable name="cilium[6].r[6,2]" valueReference="2198" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2200 -->
    <ScalarVariable name="cilium[6].r[6,3]" valueReference="2199" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2201 -->
    <ScalarVariable name="cilium[6].r[7,1]" valueReference="2200" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2202 -->
    <ScalarVariable name="cilium[6].r[7,2]" valueReference="2201" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2203 -->
    <ScalarVariable name="cilium[6].r[7,3]" valueReference="2202" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2204 -->
    <ScalarVariable name="cilium[6].r[8,1]" valueReference="2203" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2205 -->
    <ScalarVariable name="cilium[6].r[8,2]" valueReference="2204" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2206 -->
    <ScalarVariable name="cilium[6].r[8,3]" valueReference="2205" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2207 -->
    <ScalarVariable name="cilium[6].r[9,1]" valueReference="2206" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2208 -->
    <ScalarVariable name="cilium[6].r[9,2]" valueReference="2207" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2209 -->
    <ScalarVariable name="cilium[6].r[9,3]" valueReference="2208" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2210 -->
    <ScalarVariable name="cilium[6].r[10,1]" valueReference="2209" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2211 -->
    <ScalarVariable name="cilium[6].r[10,2]" valueReference="2210" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2212 -->
    <ScalarVariable name="cilium[6].r[10,3]" valueReference="2211" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2213 -->
    <ScalarVariable name="cilium[6].r[11,1]" valueReference="2212" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2214 -->
    <ScalarVariable name="cilium[6].r[11,2]" valueReference="2213" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2215 -->
    <ScalarVariable name="cilium[6].r[11,3]" valueReference="2214" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2216 -->
    <ScalarVariable name="cilium[6].r[12,1]" valueReference="2215" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2217 -->
    <ScalarVariable name="cilium[6].r[12,2]" valueReference="2216" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2218 -->
    <ScalarVariable name="cilium[6].r[12,3]" valueReference="2217" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2219 -->
    <ScalarVariable name="cilium[6].r[13,1]" valueReference="2218" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2220 -->
    <ScalarVariable name="cilium[6].r[13,2]" valueReference="2219" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2221 -->
    <ScalarVariable name="cilium[6].r[13,3]" valueReference="2220" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2222 -->
    <ScalarVariable name="cilium[6].r[14,1]" valueReference="2221" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2223 -->
    <ScalarVariable name="cilium[6].r[14,2]" valueReference="2222" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2224 -->
    <ScalarVariable name="cilium[6].r[14,3]" valueReference="2223" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2225 -->
    <ScalarVariable name="cilium[6].r[15,1]" valueReference="2224" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2226 -->
    <ScalarVariable name="cilium[6].r[15,2]" valueReference="2225" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2227 -->
    <ScalarVariable name="cilium[6].r[15,3]" valueReference="2226" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2228 -->
    <ScalarVariable name="cilium[6].r[16,1]" valueReference="2227" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2229 -->
    <ScalarVariable name="cilium[6].r[16,2]" valueReference="2228" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2230 -->
    <ScalarVariable name="cilium[6].r[16,3]" valueReference="2229" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2231 -->
    <ScalarVariable name="cilium[6].r[17,1]" valueReference="2230" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2232 -->
    <ScalarVariable name="cilium[6].r[17,2]" valueReference="2231" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2233 -->
    <ScalarVariable name="cilium[6].r[17,3]" valueReference="2232" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2234 -->
    <ScalarVariable name="cilium[6].r[18,1]" valueReference="2233" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2235 -->
    <ScalarVariable name="cilium[6].r[18,2]" valueReference="2234" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2236 -->
    <ScalarVariable name="cilium[6].r[18,3]" valueReference="2235" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2237 -->
    <ScalarVariable name="cilium[6].r[19,1]" valueReference="2236" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2238 -->
    <ScalarVariable name="cilium[6].r[19,2]" valueReference="2237" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2239 -->
    <ScalarVariable name="cilium[6].r[19,3]" valueReference="2238" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2240 -->
    <ScalarVariable name="cilium[6].r[20,1]" valueReference="2239" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2241 -->
    <ScalarVariable name="cilium[6].r[20,2]" valueReference="2240" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2242 -->
    <ScalarVariable name="cilium[6].r[20,3]" valueReference="2241" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2243 -->
    <ScalarVariable name="cilium[6].r[21,1]" valueReference="2242" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2244 -->
    <ScalarVariable name="cilium[6].r[21,2]" valueReference="2243" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2245 -->
    <ScalarVariable name="cilium[6].r[21,3]" valueReference="2244" description="Node position of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2246 -->
    <ScalarVariable name="cilium[6].v[1,1]" valueReference="2245" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2247 -->
    <ScalarVariable name="cilium[6].v[1,2]" valueReference="2246" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2248 -->
    <ScalarVariable name="cilium[6].v[1,3]" valueReference="2247" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2249 -->
    <ScalarVariable name="cilium[6].v[2,1]" valueReference="2248" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2250 -->
    <ScalarVariable name="cilium[6].v[2,2]" valueReference="2249" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2251 -->
    <ScalarVariable name="cilium[6].v[2,3]" valueReference="2250" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2252 -->
    <ScalarVariable name="cilium[6].v[3,1]" valueReference="2251" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2253 -->
    <ScalarVariable name="cilium[6].v[3,2]" valueReference="2252" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2254 -->
    <ScalarVariable name="cilium[6].v[3,3]" valueReference="2253" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2255 -->
    <ScalarVariable name="cilium[6].v[4,1]" valueReference="2254" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2256 -->
    <ScalarVariable name="cilium[6].v[4,2]" valueReference="2255" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2257 -->
    <ScalarVariable name="cilium[6].v[4,3]" valueReference="2256" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2258 -->
    <ScalarVariable name="cilium[6].v[5,1]" valueReference="2257" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2259 -->
    <ScalarVariable name="cilium[6].v[5,2]" valueReference="2258" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2260 -->
    <ScalarVariable name="cilium[6].v[5,3]" valueReference="2259" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2261 -->
    <ScalarVariable name="cilium[6].v[6,1]" valueReference="2260" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2262 -->
    <ScalarVariable name="cilium[6].v[6,2]" valueReference="2261" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2263 -->
    <ScalarVariable name="cilium[6].v[6,3]" valueReference="2262" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2264 -->
    <ScalarVariable name="cilium[6].v[7,1]" valueReference="2263" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2265 -->
    <ScalarVariable name="cilium[6].v[7,2]" valueReference="2264" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2266 -->
    <ScalarVariable name="cilium[6].v[7,3]" valueReference="2265" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2267 -->
    <ScalarVariable name="cilium[6].v[8,1]" valueReference="2266" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2268 -->
    <ScalarVariable name="cilium[6].v[8,2]" valueReference="2267" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2269 -->
    <ScalarVariable name="cilium[6].v[8,3]" valueReference="2268" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2270 -->
    <ScalarVariable name="cilium[6].v[9,1]" valueReference="2269" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2271 -->
    <ScalarVariable name="cilium[6].v[9,2]" valueReference="2270" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2272 -->
    <ScalarVariable name="cilium[6].v[9,3]" valueReference="2271" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2273 -->
    <ScalarVariable name="cilium[6].v[10,1]" valueReference="2272" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2274 -->
    <ScalarVariable name="cilium[6].v[10,2]" valueReference="2273" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2275 -->
    <ScalarVariable name="cilium[6].v[10,3]" valueReference="2274" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2276 -->
    <ScalarVariable name="cilium[6].v[11,1]" valueReference="2275" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2277 -->
    <ScalarVariable name="cilium[6].v[11,2]" valueReference="2276" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2278 -->
    <ScalarVariable name="cilium[6].v[11,3]" valueReference="2277" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2279 -->
    <ScalarVariable name="cilium[6].v[12,1]" valueReference="2278" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2280 -->
    <ScalarVariable name="cilium[6].v[12,2]" valueReference="2279" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2281 -->
    <ScalarVariable name="cilium[6].v[12,3]" valueReference="2280" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2282 -->
    <ScalarVariable name="cilium[6].v[13,1]" valueReference="2281" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2283 -->
    <ScalarVariable name="cilium[6].v[13,2]" valueReference="2282" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2284 -->
    <ScalarVariable name="cilium[6].v[13,3]" valueReference="2283" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2285 -->
    <ScalarVariable name="cilium[6].v[14,1]" valueReference="2284" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2286 -->
    <ScalarVariable name="cilium[6].v[14,2]" valueReference="2285" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2287 -->
    <ScalarVariable name="cilium[6].v[14,3]" valueReference="2286" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2288 -->
    <ScalarVariable name="cilium[6].v[15,1]" valueReference="2287" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2289 -->
    <ScalarVariable name="cilium[6].v[15,2]" valueReference="2288" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2290 -->
    <ScalarVariable name="cilium[6].v[15,3]" valueReference="2289" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2291 -->
    <ScalarVariable name="cilium[6].v[16,1]" valueReference="2290" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2292 -->
    <ScalarVariable name="cilium[6].v[16,2]" valueReference="2291" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2293 -->
    <ScalarVariable name="cilium[6].v[16,3]" valueReference="2292" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2294 -->
    <ScalarVariable name="cilium[6].v[17,1]" valueReference="2293" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2295 -->
    <ScalarVariable name="cilium[6].v[17,2]" valueReference="2294" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2296 -->
    <ScalarVariable name="cilium[6].v[17,3]" valueReference="2295" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2297 -->
    <ScalarVariable name="cilium[6].v[18,1]" valueReference="2296" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2298 -->
    <ScalarVariable name="cilium[6].v[18,2]" valueReference="2297" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2299 -->
    <ScalarVariable name="cilium[6].v[18,3]" valueReference="2298" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2300 -->
    <ScalarVariable name="cilium[6].v[19,1]" valueReference="2299" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2301 -->
    <ScalarVariable name="cilium[6].v[19,2]" valueReference="2300" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2302 -->
    <ScalarVariable name="cilium[6].v[19,3]" valueReference="2301" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2303 -->
    <ScalarVariable name="cilium[6].v[20,1]" valueReference="2302" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2304 -->
    <ScalarVariable name="cilium[6].v[20,2]" valueReference="2303" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2305 -->
    <ScalarVariable name="cilium[6].v[20,3]" valueReference="2304" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2306 -->
    <ScalarVariable name="cilium[6].v[21,1]" valueReference="2305" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2307 -->
    <ScalarVariable name="cilium[6].v[21,2]" valueReference="2306" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2308 -->
    <ScalarVariable name="cilium[6].v[21,3]" valueReference="2307" description="Node velocity of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2309 -->
    <ScalarVariable name="cilium[6].phase" valueReference="2308" description="Beat phase omega t - phi, unwrapped of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 2310 -->
    <ScalarVariable name="cilium[6].power" valueReference="2309" description="Mechanical power of the active forcing of cilium 6" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 2311 -->
    <ScalarVariable name="cilium[7].base[1]" valueReference="2310" description="Base position on the epithelium (x = 0) of cilium 7" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 2312 -->
    <ScalarVariable name="cilium[7].base[2]" valueReference="2311" description="Base position on the epithelium (x = 0) of cilium 7" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="1.2e-5"/></ScalarVariable>
    <!-- index 2313 -->
    <ScalarVariable name="cilium[7].base[3]" valueReference="2312" description="Base position on the epithelium (x = 0) of cilium 7" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 2314 -->
    <ScalarVariable name="cilium[7].phi" valueReference="2313" description="Phase phi of the active forcing, eq. (12) of cilium 7" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="4.71238898038469"/></ScalarVariable>
    <!-- index 2315 -->
    <ScalarVariable name="cilium[7].theta0" valueReference="2314" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 7" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 2316 -->
    <ScalarVariable name="cilium[7].Frest[1,1]" valueReference="2315" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2317 -->
    <ScalarVariable name="cilium[7].Frest[1,2]" valueReference="2316" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2318 -->
    <ScalarVariable name="cilium[7].Frest[1,3]" valueReference="2317" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2319 -->
    <ScalarVariable name="cilium[7].Frest[2,1]" valueReference="2318" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2320 -->
    <ScalarVariable name="cilium[7].Frest[2,2]" valueReference="2319" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2321 -->
    <ScalarVariable name="cilium[7].Frest[2,3]" valueReference="2320" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2322 -->
    <ScalarVariable name="cilium[7].Frest[3,1]" valueReference="2321" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2323 -->
    <ScalarVariable name="cilium[7].Frest[3,2]" valueReference="2322" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2324 -->
    <ScalarVariable name="cilium[7].Frest[3,3]" valueReference="2323" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2325 -->
    <ScalarVariable name="cilium[7].Frest[4,1]" valueReference="2324" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2326 -->
    <ScalarVariable name="cilium[7].Frest[4,2]" valueReference="2325" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2327 -->
    <ScalarVariable name="cilium[7].Frest[4,3]" valueReference="2326" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2328 -->
    <ScalarVariable name="cilium[7].Frest[5,1]" valueReference="2327" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2329 -->
    <ScalarVariable name="cilium[7].Frest[5,2]" valueReference="2328" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2330 -->
    <ScalarVariable name="cilium[7].Frest[5,3]" valueReference="2329" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2331 -->
    <ScalarVariable name="cilium[7].Frest[6,1]" valueReference="2330" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2332 -->
    <ScalarVariable name="cilium[7].Frest[6,2]" valueReference="2331" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2333 -->
    <ScalarVariable name="cilium[7].Frest[6,3]" valueReference="2332" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2334 -->
    <ScalarVariable name="cilium[7].Frest[7,1]" valueReference="2333" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2335 -->
    <ScalarVariable name="cilium[7].Frest[7,2]" valueReference="2334" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2336 -->
    <ScalarVariable name="cilium[7].Frest[7,3]" valueReference="2335" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2337 -->
    <ScalarVariable name="cilium[7].Frest[8,1]" valueReference="2336" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2338 -->
    <ScalarVariable name="cilium[7].Frest[8,2]" valueReference="2337" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2339 -->
    <ScalarVariable name="cilium[7].Frest[8,3]" valueReference="2338" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2340 -->
    <ScalarVariable name="cilium[7].Frest[9,1]" valueReference="2339" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2341 -->
    <ScalarVariable name="cilium[7].Frest[9,2]" valueReference="2340" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2342 -->
    <ScalarVariable name="cilium[7].Frest[9,3]" valueReference="2341" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2343 -->
    <ScalarVariable name="cilium[7].Frest[10,1]" valueReference="2342" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2344 -->
    <ScalarVariable name="cilium[7].Frest[10,2]" valueReference="2343" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2345 -->
    <ScalarVariable name="cilium[7].Frest[10,3]" valueReference="2344" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2346 -->
    <ScalarVariable name="cilium[7].Frest[11,1]" valueReference="2345" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2347 -->
    <ScalarVariable name="cilium[7].Frest[11,2]" valueReference="2346" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2348 -->
    <ScalarVariable name="cilium[7].Frest[11,3]" valueReference="2347" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2349 -->
    <ScalarVariable name="cilium[7].Frest[12,1]" valueReference="2348" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2350 -->
    <ScalarVariable name="cilium[7].Frest[12,2]" valueReference="2349" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2351 -->
    <ScalarVariable name="cilium[7].Frest[12,3]" valueReference="2350" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2352 -->
    <ScalarVariable name="cilium[7].Frest[13,1]" valueReference="2351" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2353 -->
    <ScalarVariable name="cilium[7].Frest[13,2]" valueReference="2352" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2354 -->
    <ScalarVariable name="cilium[7].Frest[13,3]" valueReference="2353" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2355 -->
    <ScalarVariable name="cilium[7].Frest[14,1]" valueReference="2354" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2356 -->
    <ScalarVariable name="cilium[7].Frest[14,2]" valueReference="2355" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2357 -->
    <ScalarVariable name="cilium[7].Frest[14,3]" valueReference="2356" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2358 -->
    <ScalarVariable name="cilium[7].Frest[15,1]" valueReference="2357" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2359 -->
    <ScalarVariable name="cilium[7].Frest[15,2]" valueReference="2358" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2360 -->
    <ScalarVariable name="cilium[7].Frest[15,3]" valueReference="2359" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2361 -->
    <ScalarVariable name="cilium[7].Frest[16,1]" valueReference="2360" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2362 -->
    <ScalarVariable name="cilium[7].Frest[16,2]" valueReference="2361" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2363 -->
    <ScalarVariable name="cilium[7].Frest[16,3]" valueReference="2362" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2364 -->
    <ScalarVariable name="cilium[7].Frest[17,1]" valueReference="2363" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2365 -->
    <ScalarVariable name="cilium[7].Frest[17,2]" valueReference="2364" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2366 -->
    <ScalarVariable name="cilium[7].Frest[17,3]" valueReference="2365" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2367 -->
    <ScalarVariable name="cilium[7].Frest[18,1]" valueReference="2366" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2368 -->
    <ScalarVariable name="cilium[7].Frest[18,2]" valueReference="2367" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2369 -->
    <ScalarVariable name="cilium[7].Frest[18,3]" valueReference="2368" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2370 -->
    <ScalarVariable name="cilium[7].Frest[19,1]" valueReference="2369" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2371 -->
    <ScalarVariable name="cilium[7].Frest[19,2]" valueReference="2370" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2372 -->
    <ScalarVariable name="cilium[7].Frest[19,3]" valueReference="2371" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2373 -->
    <ScalarVariable name="cilium[7].Frest[20,1]" valueReference="2372" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2374 -->
    <ScalarVariable name="cilium[7].Frest[20,2]" valueReference="2373" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2375 -->
    <ScalarVariable name="cilium[7].Frest[20,3]" valueReference="2374" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2376 -->
    <ScalarVariable name="cilium[7].Frest[21,1]" valueReference="2375" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2377 -->
    <ScalarVariable name="cilium[7].Frest[21,2]" valueReference="2376" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2378 -->
    <ScalarVariable name="cilium[7].Frest[21,3]" valueReference="2377" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 7" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2379 -->
    <ScalarVariable name="cilium[7].R[1,1,1]" valueReference="2378" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2380 -->
    <ScalarVariable name="cilium[7].R[1,1,2]" valueReference="2379" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2381 -->
    <ScalarVariable name="cilium[7].R[1,1,3]" valueReference="2380" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2382 -->
    <ScalarVariable name="cilium[7].R[1,2,1]" valueReference="2381" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2383 -->
    <ScalarVariable name="cilium[7].R[1,2,2]" valueReference="2382" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2384 -->
    <ScalarVariable name="cilium[7].R[1,2,3]" valueReference="2383" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2385 -->
    <ScalarVariable name="cilium[7].R[1,3,1]" valueReference="2384" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2386 -->
    <ScalarVariable name="cilium[7].R[1,3,2]" valueReference="2385" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2387 -->
    <ScalarVariable name="cilium[7].R[1,3,3]" valueReference="2386" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2388 -->
    <ScalarVariable name="cilium[7].R[2,1,1]" valueReference="2387" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2389 -->
    <ScalarVariable name="cilium[7].R[2,1,2]" valueReference="2388" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2390 -->
    <ScalarVariable name="cilium[7].R[2,1,3]" valueReference="2389" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2391 -->
    <ScalarVariable name="cilium[7].R[2,2,1]" valueReference="2390" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2392 -->
    <ScalarVariable name="cilium[7].R[2,2,2]" valueReference="2391" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2393 -->
    <ScalarVariable name="cilium[7].R[2,2,3]" valueReference="2392" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2394 -->
    <ScalarVariable name="cilium[7].R[2,3,1]" valueReference="2393" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2395 -->
    <ScalarVariable name="cilium[7].R[2,3,2]" valueReference="2394" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2396 -->
    <ScalarVariable name="cilium[7].R[2,3,3]" valueReference="2395" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2397 -->
    <ScalarVariable name="cilium[7].R[3,1,1]" valueReference="2396" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2398 -->
    <ScalarVariable name="cilium[7].R[3,1,2]" valueReference="2397" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2399 -->
    <ScalarVariable name="cilium[7].R[3,1,3]" valueReference="2398" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2400 -->
    <ScalarVariable name="cilium[7].R[3,2,1]" valueReference="2399" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2401 -->
    <ScalarVariable name="cilium[7].R[3,2,2]" valueReference="2400" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2402 -->
    <ScalarVariable name="cilium[7].R[3,2,3]" valueReference="2401" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2403 -->
    <ScalarVariable name="cilium[7].R[3,3,1]" valueReference="2402" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2404 -->
    <ScalarVariable name="cilium[7].R[3,3,2]" valueReference="2403" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2405 -->
    <ScalarVariable name="cilium[7].R[3,3,3]" valueReference="2404" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2406 -->
    <ScalarVariable name="cilium[7].R[4,1,1]" valueReference="2405" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2407 -->
    <ScalarVariable name="cilium[7].R[4,1,2]" valueReference="2406" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2408 -->
    <ScalarVariable name="cilium[7].R[4,1,3]" valueReference="2407" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2409 -->
    <ScalarVariable name="cilium[7].R[4,2,1]" valueReference="2408" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2410 -->
    <ScalarVariable name="cilium[7].R[4,2,2]" valueReference="2409" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2411 -->
    <ScalarVariable name="cilium[7].R[4,2,3]" valueReference="2410" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2412 -->
    <ScalarVariable name="cilium[7].R[4,3,1]" valueReference="2411" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2413 -->
    <ScalarVariable name="cilium[7].R[4,3,2]" valueReference="2412" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2414 -->
    <ScalarVariable name="cilium[7].R[4,3,3]" valueReference="2413" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2415 -->
    <ScalarVariable name="cilium[7].R[5,1,1]" valueReference="2414" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2416 -->
    <ScalarVariable name="cilium[7].R[5,1,2]" valueReference="2415" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2417 -->
    <ScalarVariable name="cilium[7].R[5,1,3]" valueReference="2416" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2418 -->
    <ScalarVariable name="cilium[7].R[5,2,1]" valueReference="2417" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2419 -->
    <ScalarVariable name="cilium[7].R[5,2,2]" valueReference="2418" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2420 -->
    <ScalarVariable name="cilium[7].R[5,2,3]" valueReference="2419" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2421 -->
    <ScalarVariable name="cilium[7].R[5,3,1]" valueReference="2420" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2422 -->
    <ScalarVariable name="cilium[7].R[5,3,2]" valueReference="2421" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2423 -->
    <ScalarVariable name="cilium[7].R[5,3,3]" valueReference="2422" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2424 -->
    <ScalarVariable name="cilium[7].R[6,1,1]" valueReference="2423" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2425 -->
    <ScalarVariable name="cilium[7].R[6,1,2]" valueReference="2424" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2426 -->
    <ScalarVariable name="cilium[7].R[6,1,3]" valueReference="2425" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2427 -->
    <ScalarVariable name="cilium[7].R[6,2,1]" valueReference="2426" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2428 -->
    <ScalarVariable name="cilium[7].R[6,2,2]" valueReference="2427" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2429 -->
    <ScalarVariable name="cilium[7].R[6,2,3]" valueReference="2428" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2430 -->
    <ScalarVariable name="cilium[7].R[6,3,1]" valueReference="2429" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2431 -->
    <ScalarVariable name="cilium[7].R[6,3,2]" valueReference="2430" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2432 -->
    <ScalarVariable name="cilium[7].R[6,3,3]" valueReference="2431" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2433 -->
    <ScalarVariable name="cilium[7].R[7,1,1]" valueReference="2432" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2434 -->
    <ScalarVariable name="cilium[7].R[7,1,2]" valueReference="2433" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2435 -->
    <ScalarVariable name="cilium[7].R[7,1,3]" valueReference="2434" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2436 -->
    <ScalarVariable name="cilium[7].R[7,2,1]" valueReference="2435" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2437 -->
    <ScalarVariable name="cilium[7].R[7,2,2]" valueReference="2436" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2438 -->
    <ScalarVariable name="cilium[7].R[7,2,3]" valueReference="2437" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2439 -->
    <ScalarVariable name="cilium[7].R[7,3,1]" valueReference="2438" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2440 -->
    <ScalarVariable name="cilium[7].R[7,3,2]" valueReference="2439" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2441 -->
    <ScalarVariable name="cilium[7].R[7,3,3]" valueReference="2440" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2442 -->
    <ScalarVariable name="cilium[7].R[8,1,1]" valueReference="2441" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2443 -->
    <ScalarVariable name="cilium[7].R[8,1,2]" valueReference="2442" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2444 -->
    <ScalarVariable name="cilium[7].R[8,1,3]" valueReference="2443" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2445 -->
    <ScalarVariable name="cilium[7].R[8,2,1]" valueReference="2444" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2446 -->
    <ScalarVariable name="cilium[7].R[8,2,2]" valueReference="2445" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2447 -->
    <ScalarVariable name="cilium[7].R[8,2,3]" valueReference="2446" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2448 -->
    <ScalarVariable name="cilium[7].R[8,3,1]" valueReference="2447" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2449 -->
    <ScalarVariable name="cilium[7].R[8,3,2]" valueReference="2448" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2450 -->
    <ScalarVariable name="cilium[7].R[8,3,3]" valueReference="2449" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2451 -->
    <ScalarVariable name="cilium[7].R[9,1,1]" valueReference="2450" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2452 -->
    <ScalarVariable name="cilium[7].R[9,1,2]" valueReference="2451" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2453 -->
    <ScalarVariable name="cilium[7].R[9,1,3]" valueReference="2452" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2454 -->
    <ScalarVariable name="cilium[7].R[9,2,1]" valueReference="2453" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2455 -->
    <ScalarVariable name="cilium[7].R[9,2,2]" valueReference="2454" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2456 -->
    <ScalarVariable name="cilium[7].R[9,2,3]" valueReference="2455" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2457 -->
    <ScalarVariable name="cilium[7].R[9,3,1]" valueReference="2456" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2458 -->
    <ScalarVariable name="cilium[7].R[9,3,2]" valueReference="2457" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2459 -->
    <ScalarVariable name="cilium[7].R[9,3,3]" valueReference="2458" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2460 -->
    <ScalarVariable name="cilium[7].R[10,1,1]" valueReference="2459" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2461 -->
    <ScalarVariable name="cilium[7].R[10,1,2]" valueReference="2460" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2462 -->
    <ScalarVariable name="cilium[7].R[10,1,3]" valueReference="2461" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2463 -->
    <ScalarVariable name="cilium[7].R[10,2,1]" valueReference="2462" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2464 -->
    <ScalarVariable name="cilium[7].R[10,2,2]" valueReference="2463" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2465 -->
    <ScalarVariable name="cilium[7].R[10,2,3]" valueReference="2464" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2466 -->
    <ScalarVariable name="cilium[7].R[10,3,1]" valueReference="2465" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2467 -->
    <ScalarVariable name="cilium[7].R[10,3,2]" valueReference="2466" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2468 -->
    <ScalarVariable name="cilium[7].R[10,3,3]" valueReference="2467" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2469 -->
    <ScalarVariable name="cilium[7].R[11,1,1]" valueReference="2468" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2470 -->
    <ScalarVariable name="cilium[7].R[11,1,2]" valueReference="2469" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2471 -->
    <ScalarVariable name="cilium[7].R[11,1,3]" valueReference="2470" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2472 -->
    <ScalarVariable name="cilium[7].R[11,2,1]" valueReference="2471" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2473 -->
    <ScalarVariable name="cilium[7].R[11,2,2]" valueReference="2472" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2474 -->
    <ScalarVariable name="cilium[7].R[11,2,3]" valueReference="2473" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2475 -->
    <ScalarVariable name="cilium[7].R[11,3,1]" valueReference="2474" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2476 -->
    <ScalarVariable name="cilium[7].R[11,3,2]" valueReference="2475" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2477 -->
    <ScalarVariable name="cilium[7].R[11,3,3]" valueReference="2476" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2478 -->
    <ScalarVariable name="cilium[7].R[12,1,1]" valueReference="2477" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2479 -->
    <ScalarVariable name="cilium[7].R[12,1,2]" valueReference="2478" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2480 -->
    <ScalarVariable name="cilium[7].R[12,1,3]" valueReference="2479" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2481 -->
    <ScalarVariable name="cilium[7].R[12,2,1]" valueReference="2480" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2482 -->
    <ScalarVariable name="cilium[7].R[12,2,2]" valueReference="2481" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2483 -->
    <ScalarVariable name="cilium[7].R[12,2,3]" valueReference="2482" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2484 -->
    <ScalarVariable name="cilium[7].R[12,3,1]" valueReference="2483" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2485 -->
    <ScalarVariable name="cilium[7].R[12,3,2]" valueReference="2484" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2486 -->
    <ScalarVariable name="cilium[7].R[12,3,3]" valueReference="2485" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2487 -->
    <ScalarVariable name="cilium[7].R[13,1,1]" valueReference="2486" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2488 -->
    <ScalarVariable name="cilium[7].R[13,1,2]" valueReference="2487" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2489 -->
    <ScalarVariable name="cilium[7].R[13,1,3]" valueReference="2488" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2490 -->
    <ScalarVariable name="cilium[7].R[13,2,1]" valueReference="2489" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2491 -->
    <ScalarVariable name="cilium[7].R[13,2,2]" valueReference="2490" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2492 -->
    <ScalarVariable name="cilium[7].R[13,2,3]" valueReference="2491" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2493 -->
    <ScalarVariable name="cilium[7].R[13,3,1]" valueReference="2492" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2494 -->
    <ScalarVariable name="cilium[7].R[13,3,2]" valueReference="2493" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2495 -->
    <ScalarVariable name="cilium[7].R[13,3,3]" valueReference="2494" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2496 -->
    <ScalarVariable name="cilium[7].R[14,1,1]" valueReference="2495" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2497 -->
    <ScalarVariable name="cilium[7].R[14,1,2]" valueReference="2496" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2498 -->
    <ScalarVariable name="cilium[7].R[14,1,3]" valueReference="2497" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2499 -->
    <ScalarVariable name="cilium[7].R[14,2,1]" valueReference="2498" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2500 -->
    <ScalarVariable name="cilium[7].R[14,2,2]" valueReference="2499" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2501 -->
    <ScalarVariable name="cilium[7].R[14,2,3]" valueReference="2500" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2502 -->
    <ScalarVariable name="cilium[7].R[14,3,1]" valueReference="2501" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2503 -->
    <ScalarVariable name="cilium[7].R[14,3,2]" valueReference="2502" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2504 -->
    <ScalarVariable name="cilium[7].R[14,3,3]" valueReference="2503" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2505 -->
    <ScalarVariable name="cilium[7].R[15,1,1]" valueReference="2504" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2506 -->
    <ScalarVariable name="cilium[7].R[15,1,2]" valueReference="2505" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2507 -->
    <ScalarVariable name="cilium[7].R[15,1,3]" valueReference="2506" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2508 -->
    <ScalarVariable name="cilium[7].R[15,2,1]" valueReference="2507" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2509 -->
    <ScalarVariable name="cilium[7].R[15,2,2]" valueReference="2508" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2510 -->
    <ScalarVariable name="cilium[7].R[15,2,3]" valueReference="2509" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2511 -->
    <ScalarVariable name="cilium[7].R[15,3,1]" valueReference="2510" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2512 -->
    <ScalarVariable name="cilium[7].R[15,3,2]" valueReference="2511" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2513 -->
    <ScalarVariable name="cilium[7].R[15,3,3]" valueReference="2512" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2514 -->
    <ScalarVariable name="cilium[7].R[16,1,1]" valueReference="2513" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2515 -->
    <ScalarVariable name="cilium[7].R[16,1,2]" valueReference="2514" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2516 -->
    <ScalarVariable name="cilium[7].R[16,1,3]" valueReference="2515" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2517 -->
    <ScalarVariable name="cilium[7].R[16,2,1]" valueReference="2516" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2518 -->
    <ScalarVariable name="cilium[7].R[16,2,2]" valueReference="2517" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2519 -->
    <ScalarVariable name="cilium[7].R[16,2,3]" valueReference="2518" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2520 -->
    <ScalarVariable name="cilium[7].R[16,3,1]" valueReference="2519" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2521 -->
    <ScalarVariable name="cilium[7].R[16,3,2]" valueReference="2520" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2522 -->
    <ScalarVariable name="cilium[7].R[16,3,3]" valueReference="2521" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2523 -->
    <ScalarVariable name="cilium[7].R[17,1,1]" valueReference="2522" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2524 -->
    <ScalarVariable name="cilium[7].R[17,1,2]" valueReference="2523" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2525 -->
    <ScalarVariable name="cilium[7].R[17,1,3]" valueReference="2524" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2526 -->
    <ScalarVariable name="cilium[7].R[17,2,1]" valueReference="2525" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2527 -->
    <ScalarVariable name="cilium[7].R[17,2,2]" valueReference="2526" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2528 -->
    <ScalarVariable name="cilium[7].R[17,2,3]" valueReference="2527" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2529 -->
    <ScalarVariable name="cilium[7].R[17,3,1]" valueReference="2528" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2530 -->
    <ScalarVariable name="cilium[7].R[17,3,2]" valueReference="2529" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2531 -->
    <ScalarVariable name="cilium[7].R[17,3,3]" valueReference="2530" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2532 -->
    <ScalarVariable name="cilium[7].R[18,1,1]" valueReference="2531" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2533 -->
    <ScalarVariable name="cilium[7].R[18,1,2]" valueReference="2532" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2534 -->
    <ScalarVariable name="cilium[7].R[18,1,3]" valueReference="2533" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2535 -->
    <ScalarVariable name="cilium[7].R[18,2,1]" valueReference="2534" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2536 -->
    <ScalarVariable name="cilium[7].R[18,2,2]" valueReference="2535" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2537 -->
    <ScalarVariable name="cilium[7].R[18,2,3]" valueReference="2536" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2538 -->
    <ScalarVariable name="cilium[7].R[18,3,1]" valueReference="2537" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2539 -->
    <ScalarVariable name="cilium[7].R[18,3,2]" valueReference="2538" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2540 -->
    <ScalarVariable name="cilium[7].R[18,3,3]" valueReference="2539" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2541 -->
    <ScalarVariable name="cilium[7].R[19,1,1]" valueReference="2540" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2542 -->
    <ScalarVariable name="cilium[7].R[19,1,2]" valueReference="2541" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2543 -->
    <ScalarVariable name="cilium[7].R[19,1,3]" valueReference="2542" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2544 -->
    <ScalarVariable name="cilium[7].R[19,2,1]" valueReference="2543" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2545 -->
    <ScalarVariable name="cilium[7].R[19,2,2]" valueReference="2544" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2546 -->
    <ScalarVariable name="cilium[7].R[19,2,3]" valueReference="2545" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2547 -->
    <ScalarVariable name="cilium[7].R[19,3,1]" valueReference="2546" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2548 -->
    <ScalarVariable name="cilium[7].R[19,3,2]" valueReference="2547" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2549 -->
    <ScalarVariable name="cilium[7].R[19,3,3]" valueReference="2548" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2550 -->
    <ScalarVariable name="cilium[7].R[20,1,1]" valueReference="2549" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2551 -->
    <ScalarVariable name="cilium[7].R[20,1,2]" valueReference="2550" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2552 -->
    <ScalarVariable name="cilium[7].R[20,1,3]" valueReference="2551" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2553 -->
    <ScalarVariable name="cilium[7].R[20,2,1]" valueReference="2552" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2554 -->
    <ScalarVariable name="cilium[7].R[20,2,2]" valueReference="2553" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2555 -->
    <ScalarVariable name="cilium[7].R[20,2,3]" valueReference="2554" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2556 -->
    <ScalarVariable name="cilium[7].R[20,3,1]" valueReference="2555" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2557 -->
    <ScalarVariable name="cilium[7].R[20,3,2]" valueReference="2556" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2558 -->
    <ScalarVariable name="cilium[7].R[20,3,3]" valueReference="2557" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2559 -->
    <ScalarVariable name="cilium[7].R[21,1,1]" valueReference="2558" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2560 -->
    <ScalarVariable name="cilium[7].R[21,1,2]" valueReference="2559" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2561 -->
    <ScalarVariable name="cilium[7].R[21,1,3]" valueReference="2560" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2562 -->
    <ScalarVariable name="cilium[7].R[21,2,1]" valueReference="2561" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2563 -->
    <ScalarVariable name="cilium[7].R[21,2,2]" valueReference="2562" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2564 -->
    <ScalarVariable name="cilium[7].R[21,2,3]" valueReference="2563" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2565 -->
    <ScalarVariable name="cilium[7].R[21,3,1]" valueReference="2564" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2566 -->
    <ScalarVariable name="cilium[7].R[21,3,2]" valueReference="2565" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2567 -->
    <ScalarVariable name="cilium[7].R[21,3,3]" valueReference="2566" description="Resistance tensor of the node, R = -dF/dv of cilium 7" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2568 -->
    <ScalarVariable name="cilium[7].r[1,1]" valueReference="2567" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2569 -->
    <ScalarVariable name="cilium[7].r[1,2]" valueReference="2568" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2570 -->
    <ScalarVariable name="cilium[7].r[1,3]" valueReference="2569" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2571 -->
    <ScalarVariable name="cilium[7].r[2,1]" valueReference="2570" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2572 -->
    <ScalarVariable name="cilium[7].r[2,2]" valueReference="2571" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2573 -->
    <ScalarVariable name="cilium[7].r[2,3]" valueReference="2572" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2574 -->
    <ScalarVariable name="cilium[7].r[3,1]" valueReference="2573" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2575 -->
    <ScalarVariable name="cilium[7].r[3,2]" valueReference="2574" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2576 -->
    <ScalarVariable name="cilium[7].r[3,3]" valueReference="2575" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2577 -->
    <ScalarVariable name="cilium[7].r[4,1]" valueReference="2576" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2578 -->
    <ScalarVariable name="cilium[7].r[4,2]" valueReference="2577" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2579 -->
    <ScalarVariable name="cilium[7].r[4,3]" valueReference="2578" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2580 -->
    <ScalarVariable name="cilium[7].r[5,1]" valueReference="2579" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2581 -->
    <ScalarVariable name="cilium[7].r[5,2]" valueReference="2580" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2582 -->
    <ScalarVariable name="cilium[7].r[5,3]" valueReference="2581" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2583 -->
    <ScalarVariable name="cilium[7].r[6,1]" valueReference="2582" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2584 -->
    <ScalarVariable name="cilium[7].r[6,2]" valueReference="2583" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2585 -->
    <ScalarVariable name="cilium[7].r[6,3]" valueReference="2584" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2586 -->
    <ScalarVariable name="cilium[7].r[7,1]" valueReference="2585" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2587 -->
    <ScalarVariable name="cilium[7].r[7,2]" valueReference="2586" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2588 -->
    <ScalarVariable name="cilium[7].r[7,3]" valueReference="2587" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2589 -->
    <ScalarVariable name="cilium[7].r[8,1]" valueReference="2588" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2590 -->
    <ScalarVariable name="cilium[7].r[8,2]" valueReference="2589" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2591 -->
    <ScalarVariable name="cilium[7].r[8,3]" valueReference="2590" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2592 -->
    <ScalarVariable name="cilium[7].r[9,1]" valueReference="2591" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2593 -->
    <ScalarVariable name="cilium[7].r[9,2]" valueReference="2592" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2594 -->
    <ScalarVariable name="cilium[7].r[9,3]" valueReference="2593" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2595 -->
    <ScalarVariable name="cilium[7].r[10,1]" valueReference="2594" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2596 -->
    <ScalarVariable name="cilium[7].r[10,2]" valueReference="2595" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2597 -->
    <ScalarVariable name="cilium[7].r[10,3]" valueReference="2596" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2598 -->
    <ScalarVariable name="cilium[7].r[11,1]" valueReference="2597" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2599 -->
    <ScalarVariable name="cilium[7].r[11,2]" valueReference="2598" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2600 -->
    <ScalarVariable name="cilium[7].r[11,3]" valueReference="2599" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2601 -->
    <ScalarVariable name="cilium[7].r[12,1]" valueReference="2600" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2602 -->
    <ScalarVariable name="cilium[7].r[12,2]" valueReference="2601" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2603 -->
    <ScalarVariable name="cilium[7].r[12,3]" valueReference="2602" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2604 -->
    <ScalarVariable name="cilium[7].r[13,1]" valueReference="2603" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2605 -->
    <ScalarVariable name="cilium[7].r[13,2]" valueReference="2604" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2606 -->
    <ScalarVariable name="cilium[7].r[13,3]" valueReference="2605" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2607 -->
    <ScalarVariable name="cilium[7].r[14,1]" valueReference="2606" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2608 -->
    <ScalarVariable name="cilium[7].r[14,2]" valueReference="2607" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2609 -->
    <ScalarVariable name="cilium[7].r[14,3]" valueReference="2608" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2610 -->
    <ScalarVariable name="cilium[7].r[15,1]" valueReference="2609" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2611 -->
    <ScalarVariable name="cilium[7].r[15,2]" valueReference="2610" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2612 -->
    <ScalarVariable name="cilium[7].r[15,3]" valueReference="2611" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2613 -->
    <ScalarVariable name="cilium[7].r[16,1]" valueReference="2612" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2614 -->
    <ScalarVariable name="cilium[7].r[16,2]" valueReference="2613" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2615 -->
    <ScalarVariable name="cilium[7].r[16,3]" valueReference="2614" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2616 -->
    <ScalarVariable name="cilium[7].r[17,1]" valueReference="2615" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2617 -->
    <ScalarVariable name="cilium[7].r[17,2]" valueReference="2616" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2618 -->
    <ScalarVariable name="cilium[7].r[17,3]" valueReference="2617" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2619 -->
    <ScalarVariable name="cilium[7].r[18,1]" valueReference="2618" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2620 -->
    <ScalarVariable name="cilium[7].r[18,2]" valueReference="2619" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2621 -->
    <ScalarVariable name="cilium[7].r[18,3]" valueReference="2620" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2622 -->
    <ScalarVariable name="cilium[7].r[19,1]" valueReference="2621" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2623 -->
    <ScalarVariable name="cilium[7].r[19,2]" valueReference="2622" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2624 -->
    <ScalarVariable name="cilium[7].r[19,3]" valueReference="2623" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2625 -->
    <ScalarVariable name="cilium[7].r[20,1]" valueReference="2624" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2626 -->
    <ScalarVariable name="cilium[7].r[20,2]" valueReference="2625" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2627 -->
    <ScalarVariable name="cilium[7].r[20,3]" valueReference="2626" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2628 -->
    <ScalarVariable name="cilium[7].r[21,1]" valueReference="2627" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2629 -->
    <ScalarVariable name="cilium[7].r[21,2]" valueReference="2628" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2630 -->
    <ScalarVariable name="cilium[7].r[21,3]" valueReference="2629" description="Node position of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2631 -->
    <ScalarVariable name="cilium[7].v[1,1]" valueReference="2630" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2632 -->
    <ScalarVariable name="cilium[7].v[1,2]" valueReference="2631" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2633 -->
    <ScalarVariable name="cilium[7].v[1,3]" valueReference="2632" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2634 -->
    <ScalarVariable name="cilium[7].v[2,1]" valueReference="2633" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2635 -->
    <ScalarVariable name="cilium[7].v[2,2]" valueReference="2634" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2636 -->
    <ScalarVariable name="cilium[7].v[2,3]" valueReference="2635" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2637 -->
    <ScalarVariable name="cilium[7].v[3,1]" valueReference="2636" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2638 -->
    <ScalarVariable name="cilium[7].v[3,2]" valueReference="2637" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2639 -->
    <ScalarVariable name="cilium[7].v[3,3]" valueReference="2638" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2640 -->
    <ScalarVariable name="cilium[7].v[4,1]" valueReference="2639" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2641 -->
    <ScalarVariable name="cilium[7].v[4,2]" valueReference="2640" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2642 -->
    <ScalarVariable name="cilium[7].v[4,3]" valueReference="2641" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2643 -->
    <ScalarVariable name="cilium[7].v[5,1]" valueReference="2642" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2644 -->
    <ScalarVariable name="cilium[7].v[5,2]" valueReference="2643" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2645 -->
    <ScalarVariable name="cilium[7].v[5,3]" valueReference="2644" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2646 -->
    <ScalarVariable name="cilium[7].v[6,1]" valueReference="2645" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2647 -->
    <ScalarVariable name="cilium[7].v[6,2]" valueReference="2646" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2648 -->
    <ScalarVariable name="cilium[7].v[6,3]" valueReference="2647" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2649 -->
    <ScalarVariable name="cilium[7].v[7,1]" valueReference="2648" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2650 -->
    <ScalarVariable name="cilium[7].v[7,2]" valueReference="2649" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2651 -->
    <ScalarVariable name="cilium[7].v[7,3]" valueReference="2650" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2652 -->
    <ScalarVariable name="cilium[7].v[8,1]" valueReference="2651" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2653 -->
    <ScalarVariable name="cilium[7].v[8,2]" valueReference="2652" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2654 -->
    <ScalarVariable name="cilium[7].v[8,3]" valueReference="2653" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2655 -->
    <ScalarVariable name="cilium[7].v[9,1]" valueReference="2654" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2656 -->
    <ScalarVariable name="cilium[7].v[9,2]" valueReference="2655" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2657 -->
    <ScalarVariable name="cilium[7].v[9,3]" valueReference="2656" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2658 -->
    <ScalarVariable name="cilium[7].v[10,1]" valueReference="2657" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2659 -->
    <ScalarVariable name="cilium[7].v[10,2]" valueReference="2658" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2660 -->
    <ScalarVariable name="cilium[7].v[10,3]" valueReference="2659" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2661 -->
    <ScalarVariable name="cilium[7].v[11,1]" valueReference="2660" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2662 -->
    <ScalarVariable name="cilium[7].v[11,2]" valueReference="2661" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2663 -->
    <ScalarVariable name="cilium[7].v[11,3]" valueReference="2662" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2664 -->
    <ScalarVariable name="cilium[7].v[12,1]" valueReference="2663" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2665 -->
    <ScalarVariable name="cilium[7].v[12,2]" valueReference="2664" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2666 -->
    <ScalarVariable name="cilium[7].v[12,3]" valueReference="2665" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2667 -->
    <ScalarVariable name="cilium[7].v[13,1]" valueReference="2666" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2668 -->
    <ScalarVariable name="cilium[7].v[13,2]" valueReference="2667" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2669 -->
    <ScalarVariable name="cilium[7].v[13,3]" valueReference="2668" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2670 -->
    <ScalarVariable name="cilium[7].v[14,1]" valueReference="2669" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2671 -->
    <ScalarVariable name="cilium[7].v[14,2]" valueReference="2670" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2672 -->
    <ScalarVariable name="cilium[7].v[14,3]" valueReference="2671" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2673 -->
    <ScalarVariable name="cilium[7].v[15,1]" valueReference="2672" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2674 -->
    <ScalarVariable name="cilium[7].v[15,2]" valueReference="2673" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2675 -->
    <ScalarVariable name="cilium[7].v[15,3]" valueReference="2674" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2676 -->
    <ScalarVariable name="cilium[7].v[16,1]" valueReference="2675" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2677 -->
    <ScalarVariable name="cilium[7].v[16,2]" valueReference="2676" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2678 -->
    <ScalarVariable name="cilium[7].v[16,3]" valueReference="2677" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2679 -->
    <ScalarVariable name="cilium[7].v[17,1]" valueReference="2678" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2680 -->
    <ScalarVariable name="cilium[7].v[17,2]" valueReference="2679" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2681 -->
    <ScalarVariable name="cilium[7].v[17,3]" valueReference="2680" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2682 -->
    <ScalarVariable name="cilium[7].v[18,1]" valueReference="2681" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2683 -->
    <ScalarVariable name="cilium[7].v[18,2]" valueReference="2682" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2684 -->
    <ScalarVariable name="cilium[7].v[18,3]" valueReference="2683" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2685 -->
    <ScalarVariable name="cilium[7].v[19,1]" valueReference="2684" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2686 -->
    <ScalarVariable name="cilium[7].v[19,2]" valueReference="2685" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2687 -->
    <ScalarVariable name="cilium[7].v[19,3]" valueReference="2686" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2688 -->
    <ScalarVariable name="cilium[7].v[20,1]" valueReference="2687" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2689 -->
    <ScalarVariable name="cilium[7].v[20,2]" valueReference="2688" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2690 -->
    <ScalarVariable name="cilium[7].v[20,3]" valueReference="2689" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2691 -->
    <ScalarVariable name="cilium[7].v[21,1]" valueReference="2690" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2692 -->
    <ScalarVariable name="cilium[7].v[21,2]" valueReference="2691" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2693 -->
    <ScalarVariable name="cilium[7].v[21,3]" valueReference="2692" description="Node velocity of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 2694 -->
    <ScalarVariable name="cilium[7].phase" valueReference="2693" description="Beat phase omega t - phi, unwrapped of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 2695 -->
    <ScalarVariable name="cilium[7].power" valueReference="2694" description="Mechanical power of the active forcing of cilium 7" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 2696 -->
    <ScalarVariable name="cilium[8].base[1]" valueReference="2695" description="Base position on the epithelium (x = 0) of cilium 8" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 2697 -->
    <ScalarVariable name="cilium[8].base[2]" valueReference="2696" description="Base position on the epithelium (x = 0) of cilium 8" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="1.4e-5"/></ScalarVariable>
    <!-- index 2698 -->
    <ScalarVariable name="cilium[8].base[3]" valueReference="2697" description="Base position on the epithelium (x = 0) of cilium 8" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 2699 -->
    <ScalarVariable name="cilium[8].phi" valueReference="2698" description="Phase phi of the active forcing, eq. (12) of cilium 8" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="5.497787143782138"/></ScalarVariable>
    <!-- index 2700 -->
    <ScalarVariable name="cilium[8].theta0" valueReference="2699" description="Initial bend at rest (tip tangent angle of a circular arc, 0 = straight) of cilium 8" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.0"/></ScalarVariable>
    <!-- index 2701 -->
    <ScalarVariable name="cilium[8].Frest[1,1]" valueReference="2700" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2702 -->
    <ScalarVariable name="cilium[8].Frest[1,2]" valueReference="2701" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2703 -->
    <ScalarVariable name="cilium[8].Frest[1,3]" valueReference="2702" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2704 -->
    <ScalarVariable name="cilium[8].Frest[2,1]" valueReference="2703" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2705 -->
    <ScalarVariable name="cilium[8].Frest[2,2]" valueReference="2704" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2706 -->
    <ScalarVariable name="cilium[8].Frest[2,3]" valueReference="2705" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2707 -->
    <ScalarVariable name="cilium[8].Frest[3,1]" valueReference="2706" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2708 -->
    <ScalarVariable name="cilium[8].Frest[3,2]" valueReference="2707" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2709 -->
    <ScalarVariable name="cilium[8].Frest[3,3]" valueReference="2708" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2710 -->
    <ScalarVariable name="cilium[8].Frest[4,1]" valueReference="2709" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2711 -->
    <ScalarVariable name="cilium[8].Frest[4,2]" valueReference="2710" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2712 -->
    <ScalarVariable name="cilium[8].Frest[4,3]" valueReference="2711" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2713 -->
    <ScalarVariable name="cilium[8].Frest[5,1]" valueReference="2712" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2714 -->
    <ScalarVariable name="cilium[8].Frest[5,2]" valueReference="2713" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2715 -->
    <ScalarVariable name="cilium[8].Frest[5,3]" valueReference="2714" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2716 -->
    <ScalarVariable name="cilium[8].Frest[6,1]" valueReference="2715" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2717 -->
    <ScalarVariable name="cilium[8].Frest[6,2]" valueReference="2716" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2718 -->
    <ScalarVariable name="cilium[8].Frest[6,3]" valueReference="2717" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2719 -->
    <ScalarVariable name="cilium[8].Frest[7,1]" valueReference="2718" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2720 -->
    <ScalarVariable name="cilium[8].Frest[7,2]" valueReference="2719" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2721 -->
    <ScalarVariable name="cilium[8].Frest[7,3]" valueReference="2720" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2722 -->
    <ScalarVariable name="cilium[8].Frest[8,1]" valueReference="2721" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2723 -->
    <ScalarVariable name="cilium[8].Frest[8,2]" valueReference="2722" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2724 -->
    <ScalarVariable name="cilium[8].Frest[8,3]" valueReference="2723" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2725 -->
    <ScalarVariable name="cilium[8].Frest[9,1]" valueReference="2724" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2726 -->
    <ScalarVariable name="cilium[8].Frest[9,2]" valueReference="2725" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2727 -->
    <ScalarVariable name="cilium[8].Frest[9,3]" valueReference="2726" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2728 -->
    <ScalarVariable name="cilium[8].Frest[10,1]" valueReference="2727" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2729 -->
    <ScalarVariable name="cilium[8].Frest[10,2]" valueReference="2728" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2730 -->
    <ScalarVariable name="cilium[8].Frest[10,3]" valueReference="2729" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2731 -->
    <ScalarVariable name="cilium[8].Frest[11,1]" valueReference="2730" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2732 -->
    <ScalarVariable name="cilium[8].Frest[11,2]" valueReference="2731" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2733 -->
    <ScalarVariable name="cilium[8].Frest[11,3]" valueReference="2732" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2734 -->
    <ScalarVariable name="cilium[8].Frest[12,1]" valueReference="2733" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2735 -->
    <ScalarVariable name="cilium[8].Frest[12,2]" valueReference="2734" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2736 -->
    <ScalarVariable name="cilium[8].Frest[12,3]" valueReference="2735" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2737 -->
    <ScalarVariable name="cilium[8].Frest[13,1]" valueReference="2736" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2738 -->
    <ScalarVariable name="cilium[8].Frest[13,2]" valueReference="2737" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2739 -->
    <ScalarVariable name="cilium[8].Frest[13,3]" valueReference="2738" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2740 -->
    <ScalarVariable name="cilium[8].Frest[14,1]" valueReference="2739" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2741 -->
    <ScalarVariable name="cilium[8].Frest[14,2]" valueReference="2740" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2742 -->
    <ScalarVariable name="cilium[8].Frest[14,3]" valueReference="2741" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2743 -->
    <ScalarVariable name="cilium[8].Frest[15,1]" valueReference="2742" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2744 -->
    <ScalarVariable name="cilium[8].Frest[15,2]" valueReference="2743" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2745 -->
    <ScalarVariable name="cilium[8].Frest[15,3]" valueReference="2744" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2746 -->
    <ScalarVariable name="cilium[8].Frest[16,1]" valueReference="2745" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2747 -->
    <ScalarVariable name="cilium[8].Frest[16,2]" valueReference="2746" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2748 -->
    <ScalarVariable name="cilium[8].Frest[16,3]" valueReference="2747" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2749 -->
    <ScalarVariable name="cilium[8].Frest[17,1]" valueReference="2748" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2750 -->
    <ScalarVariable name="cilium[8].Frest[17,2]" valueReference="2749" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2751 -->
    <ScalarVariable name="cilium[8].Frest[17,3]" valueReference="2750" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2752 -->
    <ScalarVariable name="cilium[8].Frest[18,1]" valueReference="2751" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2753 -->
    <ScalarVariable name="cilium[8].Frest[18,2]" valueReference="2752" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2754 -->
    <ScalarVariable name="cilium[8].Frest[18,3]" valueReference="2753" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2755 -->
    <ScalarVariable name="cilium[8].Frest[19,1]" valueReference="2754" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2756 -->
    <ScalarVariable name="cilium[8].Frest[19,2]" valueReference="2755" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2757 -->
    <ScalarVariable name="cilium[8].Frest[19,3]" valueReference="2756" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2758 -->
    <ScalarVariable name="cilium[8].Frest[20,1]" valueReference="2757" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2759 -->
    <ScalarVariable name="cilium[8].Frest[20,2]" valueReference="2758" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2760 -->
    <ScalarVariable name="cilium[8].Frest[20,3]" valueReference="2759" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2761 -->
    <ScalarVariable name="cilium[8].Frest[21,1]" valueReference="2760" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2762 -->
    <ScalarVariable name="cilium[8].Frest[21,2]" valueReference="2761" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2763 -->
    <ScalarVariable name="cilium[8].Frest[21,3]" valueReference="2762" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 8" causality="input" variability="continuous"><Real unit="N" start="0.0"/></ScalarVariable>
    <!-- index 2764 -->
    <ScalarVariable name="cilium[8].R[1,1,1]" valueReference="2763" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2765 -->
    <ScalarVariable name="cilium[8].R[1,1,2]" valueReference="2764" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2766 -->
    <ScalarVariable name="cilium[8].R[1,1,3]" valueReference="2765" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2767 -->
    <ScalarVariable name="cilium[8].R[1,2,1]" valueReference="2766" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2768 -->
    <ScalarVariable name="cilium[8].R[1,2,2]" valueReference="2767" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2769 -->
    <ScalarVariable name="cilium[8].R[1,2,3]" valueReference="2768" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2770 -->
    <ScalarVariable name="cilium[8].R[1,3,1]" valueReference="2769" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2771 -->
    <ScalarVariable name="cilium[8].R[1,3,2]" valueReference="2770" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2772 -->
    <ScalarVariable name="cilium[8].R[1,3,3]" valueReference="2771" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2773 -->
    <ScalarVariable name="cilium[8].R[2,1,1]" valueReference="2772" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2774 -->
    <ScalarVariable name="cilium[8].R[2,1,2]" valueReference="2773" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2775 -->
    <ScalarVariable name="cilium[8].R[2,1,3]" valueReference="2774" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2776 -->
    <ScalarVariable name="cilium[8].R[2,2,1]" valueReference="2775" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2777 -->
    <ScalarVariable name="cilium[8].R[2,2,2]" valueReference="2776" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2778 -->
    <ScalarVariable name="cilium[8].R[2,2,3]" valueReference="2777" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2779 -->
    <ScalarVariable name="cilium[8].R[2,3,1]" valueReference="2778" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2780 -->
    <ScalarVariable name="cilium[8].R[2,3,2]" valueReference="2779" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2781 -->
    <ScalarVariable name="cilium[8].R[2,3,3]" valueReference="2780" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2782 -->
    <ScalarVariable name="cilium[8].R[3,1,1]" valueReference="2781" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2783 -->
    <ScalarVariable name="cilium[8].R[3,1,2]" valueReference="2782" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2784 -->
    <ScalarVariable name="cilium[8].R[3,1,3]" valueReference="2783" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2785 -->
    <ScalarVariable name="cilium[8].R[3,2,1]" valueReference="2784" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2786 -->
    <ScalarVariable name="cilium[8].R[3,2,2]" valueReference="2785" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2787 -->
    <ScalarVariable name="cilium[8].R[3,2,3]" valueReference="2786" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2788 -->
    <ScalarVariable name="cilium[8].R[3,3,1]" valueReference="2787" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2789 -->
    <ScalarVariable name="cilium[8].R[3,3,2]" valueReference="2788" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2790 -->
    <ScalarVariable name="cilium[8].R[3,3,3]" valueReference="2789" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2791 -->
    <ScalarVariable name="cilium[8].R[4,1,1]" valueReference="2790" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2792 -->
    <ScalarVariable name="cilium[8].R[4,1,2]" valueReference="2791" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2793 -->
    <ScalarVariable name="cilium[8].R[4,1,3]" valueReference="2792" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2794 -->
    <ScalarVariable name="cilium[8].R[4,2,1]" valueReference="2793" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2795 -->
    <ScalarVariable name="cilium[8].R[4,2,2]" valueReference="2794" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2796 -->
    <ScalarVariable name="cilium[8].R[4,2,3]" valueReference="2795" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2797 -->
    <ScalarVariable name="cilium[8].R[4,3,1]" valueReference="2796" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2798 -->
    <ScalarVariable name="cilium[8].R[4,3,2]" valueReference="2797" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2799 -->
    <ScalarVariable name="cilium[8].R[4,3,3]" valueReference="2798" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2800 -->
    <ScalarVariable name="cilium[8].R[5,1,1]" valueReference="2799" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2801 -->
    <ScalarVariable name="cilium[8].R[5,1,2]" valueReference="2800" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2802 -->
    <ScalarVariable name="cilium[8].R[5,1,3]" valueReference="2801" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2803 -->
    <ScalarVariable name="cilium[8].R[5,2,1]" valueReference="2802" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2804 -->
    <ScalarVariable name="cilium[8].R[5,2,2]" valueReference="2803" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2805 -->
    <ScalarVariable name="cilium[8].R[5,2,3]" valueReference="2804" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2806 -->
    <ScalarVariable name="cilium[8].R[5,3,1]" valueReference="2805" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2807 -->
    <ScalarVariable name="cilium[8].R[5,3,2]" valueReference="2806" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2808 -->
    <ScalarVariable name="cilium[8].R[5,3,3]" valueReference="2807" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2809 -->
    <ScalarVariable name="cilium[8].R[6,1,1]" valueReference="2808" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2810 -->
    <ScalarVariable name="cilium[8].R[6,1,2]" valueReference="2809" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2811 -->
    <ScalarVariable name="cilium[8].R[6,1,3]" valueReference="2810" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2812 -->
    <ScalarVariable name="cilium[8].R[6,2,1]" valueReference="2811" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2813 -->
    <ScalarVariable name="cilium[8].R[6,2,2]" valueReference="2812" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2814 -->
    <ScalarVariable name="cilium[8].R[6,2,3]" valueReference="2813" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2815 -->
    <ScalarVariable name="cilium[8].R[6,3,1]" valueReference="2814" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2816 -->
    <ScalarVariable name="cilium[8].R[6,3,2]" valueReference="2815" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2817 -->
    <ScalarVariable name="cilium[8].R[6,3,3]" valueReference="2816" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2818 -->
    <ScalarVariable name="cilium[8].R[7,1,1]" valueReference="2817" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2819 -->
    <ScalarVariable name="cilium[8].R[7,1,2]" valueReference="2818" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2820 -->
    <ScalarVariable name="cilium[8].R[7,1,3]" valueReference="2819" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2821 -->
    <ScalarVariable name="cilium[8].R[7,2,1]" valueReference="2820" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2822 -->
    <ScalarVariable name="cilium[8].R[7,2,2]" valueReference="2821" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2823 -->
    <ScalarVariable name="cilium[8].R[7,2,3]" valueReference="2822" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2824 -->
    <ScalarVariable name="cilium[8].R[7,3,1]" valueReference="2823" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2825 -->
    <ScalarVariable name="cilium[8].R[7,3,2]" valueReference="2824" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2826 -->
    <ScalarVariable name="cilium[8].R[7,3,3]" valueReference="2825" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2827 -->
    <ScalarVariable name="cilium[8].R[8,1,1]" valueReference="2826" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2828 -->
    <ScalarVariable name="cilium[8].R[8,1,2]" valueReference="2827" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2829 -->
    <ScalarVariable name="cilium[8].R[8,1,3]" valueReference="2828" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2830 -->
    <ScalarVariable name="cilium[8].R[8,2,1]" valueReference="2829" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2831 -->
    <ScalarVariable name="cilium[8].R[8,2,2]" valueReference="2830" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2832 -->
    <ScalarVariable name="cilium[8].R[8,2,3]" valueReference="2831" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2833 -->
    <ScalarVariable name="cilium[8].R[8,3,1]" valueReference="2832" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2834 -->
    <ScalarVariable name="cilium[8].R[8,3,2]" valueReference="2833" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2835 -->
    <ScalarVariable name="cilium[8].R[8,3,3]" valueReference="2834" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2836 -->
    <ScalarVariable name="cilium[8].R[9,1,1]" valueReference="2835" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2837 -->
    <ScalarVariable name="cilium[8].R[9,1,2]" valueReference="2836" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2838 -->
    <ScalarVariable name="cilium[8].R[9,1,3]" valueReference="2837" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2839 -->
    <ScalarVariable name="cilium[8].R[9,2,1]" valueReference="2838" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2840 -->
    <ScalarVariable name="cilium[8].R[9,2,2]" valueReference="2839" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2841 -->
    <ScalarVariable name="cilium[8].R[9,2,3]" valueReference="2840" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2842 -->
    <ScalarVariable name="cilium[8].R[9,3,1]" valueReference="2841" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2843 -->
    <ScalarVariable name="cilium[8].R[9,3,2]" valueReference="2842" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2844 -->
    <ScalarVariable name="cilium[8].R[9,3,3]" valueReference="2843" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2845 -->
    <ScalarVariable name="cilium[8].R[10,1,1]" valueReference="2844" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2846 -->
    <ScalarVariable name="cilium[8].R[10,1,2]" valueReference="2845" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2847 -->
    <ScalarVariable name="cilium[8].R[10,1,3]" valueReference="2846" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2848 -->
    <ScalarVariable name="cilium[8].R[10,2,1]" valueReference="2847" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2849 -->
    <ScalarVariable name="cilium[8].R[10,2,2]" valueReference="2848" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2850 -->
    <ScalarVariable name="cilium[8].R[10,2,3]" valueReference="2849" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2851 -->
    <ScalarVariable name="cilium[8].R[10,3,1]" valueReference="2850" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2852 -->
    <ScalarVariable name="cilium[8].R[10,3,2]" valueReference="2851" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2853 -->
    <ScalarVariable name="cilium[8].R[10,3,3]" valueReference="2852" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2854 -->
    <ScalarVariable name="cilium[8].R[11,1,1]" valueReference="2853" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2855 -->
    <ScalarVariable name="cilium[8].R[11,1,2]" valueReference="2854" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2856 -->
    <ScalarVariable name="cilium[8].R[11,1,3]" valueReference="2855" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2857 -->
    <ScalarVariable name="cilium[8].R[11,2,1]" valueReference="2856" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2858 -->
    <ScalarVariable name="cilium[8].R[11,2,2]" valueReference="2857" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2859 -->
    <ScalarVariable name="cilium[8].R[11,2,3]" valueReference="2858" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2860 -->
    <ScalarVariable name="cilium[8].R[11,3,1]" valueReference="2859" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2861 -->
    <ScalarVariable name="cilium[8].R[11,3,2]" valueReference="2860" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2862 -->
    <ScalarVariable name="cilium[8].R[11,3,3]" valueReference="2861" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2863 -->
    <ScalarVariable name="cilium[8].R[12,1,1]" valueReference="2862" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2864 -->
    <ScalarVariable name="cilium[8].R[12,1,2]" valueReference="2863" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2865 -->
    <ScalarVariable name="cilium[8].R[12,1,3]" valueReference="2864" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2866 -->
    <ScalarVariable name="cilium[8].R[12,2,1]" valueReference="2865" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2867 -->
    <ScalarVariable name="cilium[8].R[12,2,2]" valueReference="2866" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2868 -->
    <ScalarVariable name="cilium[8].R[12,2,3]" valueReference="2867" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2869 -->
    <ScalarVariable name="cilium[8].R[12,3,1]" valueReference="2868" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2870 -->
    <ScalarVariable name="cilium[8].R[12,3,2]" valueReference="2869" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2871 -->
    <ScalarVariable name="cilium[8].R[12,3,3]" valueReference="2870" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2872 -->
    <ScalarVariable name="cilium[8].R[13,1,1]" valueReference="2871" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2873 -->
    <ScalarVariable name="cilium[8].R[13,1,2]" valueReference="2872" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2874 -->
    <ScalarVariable name="cilium[8].R[13,1,3]" valueReference="2873" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2875 -->
    <ScalarVariable name="cilium[8].R[13,2,1]" valueReference="2874" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2876 -->
    <ScalarVariable name="cilium[8].R[13,2,2]" valueReference="2875" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2877 -->
    <ScalarVariable name="cilium[8].R[13,2,3]" valueReference="2876" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2878 -->
    <ScalarVariable name="cilium[8].R[13,3,1]" valueReference="2877" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2879 -->
    <ScalarVariable name="cilium[8].R[13,3,2]" valueReference="2878" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2880 -->
    <ScalarVariable name="cilium[8].R[13,3,3]" valueReference="2879" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2881 -->
    <ScalarVariable name="cilium[8].R[14,1,1]" valueReference="2880" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2882 -->
    <ScalarVariable name="cilium[8].R[14,1,2]" valueReference="2881" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2883 -->
    <ScalarVariable name="cilium[8].R[14,1,3]" valueReference="2882" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2884 -->
    <ScalarVariable name="cilium[8].R[14,2,1]" valueReference="2883" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2885 -->
    <ScalarVariable name="cilium[8].R[14,2,2]" valueReference="2884" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2886 -->
    <ScalarVariable name="cilium[8].R[14,2,3]" valueReference="2885" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2887 -->
    <ScalarVariable name="cilium[8].R[14,3,1]" valueReference="2886" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2888 -->
    <ScalarVariable name="cilium[8].R[14,3,2]" valueReference="2887" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2889 -->
    <ScalarVariable name="cilium[8].R[14,3,3]" valueReference="2888" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2890 -->
    <ScalarVariable name="cilium[8].R[15,1,1]" valueReference="2889" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2891 -->
    <ScalarVariable name="cilium[8].R[15,1,2]" valueReference="2890" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2892 -->
    <ScalarVariable name="cilium[8].R[15,1,3]" valueReference="2891" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2893 -->
    <ScalarVariable name="cilium[8].R[15,2,1]" valueReference="2892" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2894 -->
    <ScalarVariable name="cilium[8].R[15,2,2]" valueReference="2893" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2895 -->
    <ScalarVariable name="cilium[8].R[15,2,3]" valueReference="2894" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2896 -->
    <ScalarVariable name="cilium[8].R[15,3,1]" valueReference="2895" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2897 -->
    <ScalarVariable name="cilium[8].R[15,3,2]" valueReference="2896" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2898 -->
    <ScalarVariable name="cilium[8].R[15,3,3]" valueReference="2897" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2899 -->
    <ScalarVariable name="cilium[8].R[16,1,1]" valueReference="2898" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2900 -->
    <ScalarVariable name="cilium[8].R[16,1,2]" valueReference="2899" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2901 -->
    <ScalarVariable name="cilium[8].R[16,1,3]" valueReference="2900" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2902 -->
    <ScalarVariable name="cilium[8].R[16,2,1]" valueReference="2901" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2903 -->
    <ScalarVariable name="cilium[8].R[16,2,2]" valueReference="2902" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2904 -->
    <ScalarVariable name="cilium[8].R[16,2,3]" valueReference="2903" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2905 -->
    <ScalarVariable name="cilium[8].R[16,3,1]" valueReference="2904" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2906 -->
    <ScalarVariable name="cilium[8].R[16,3,2]" valueReference="2905" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2907 -->
    <ScalarVariable name="cilium[8].R[16,3,3]" valueReference="2906" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2908 -->
    <ScalarVariable name="cilium[8].R[17,1,1]" valueReference="2907" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2909 -->
    <ScalarVariable name="cilium[8].R[17,1,2]" valueReference="2908" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2910 -->
    <ScalarVariable name="cilium[8].R[17,1,3]" valueReference="2909" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2911 -->
    <ScalarVariable name="cilium[8].R[17,2,1]" valueReference="2910" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2912 -->
    <ScalarVariable name="cilium[8].R[17,2,2]" valueReference="2911" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2913 -->
    <ScalarVariable name="cilium[8].R[17,2,3]" valueReference="2912" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2914 -->
    <ScalarVariable name="cilium[8].R[17,3,1]" valueReference="2913" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2915 -->
    <ScalarVariable name="cilium[8].R[17,3,2]" valueReference="2914" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2916 -->
    <ScalarVariable name="cilium[8].R[17,3,3]" valueReference="2915" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2917 -->
    <ScalarVariable name="cilium[8].R[18,1,1]" valueReference="2916" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2918 -->
    <ScalarVariable name="cilium[8].R[18,1,2]" valueReference="2917" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2919 -->
    <ScalarVariable name="cilium[8].R[18,1,3]" valueReference="2918" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2920 -->
    <ScalarVariable name="cilium[8].R[18,2,1]" valueReference="2919" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2921 -->
    <ScalarVariable name="cilium[8].R[18,2,2]" valueReference="2920" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2922 -->
    <ScalarVariable name="cilium[8].R[18,2,3]" valueReference="2921" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2923 -->
    <ScalarVariable name="cilium[8].R[18,3,1]" valueReference="2922" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2924 -->
    <ScalarVariable name="cilium[8].R[18,3,2]" valueReference="2923" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2925 -->
    <ScalarVariable name="cilium[8].R[18,3,3]" valueReference="2924" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2926 -->
    <ScalarVariable name="cilium[8].R[19,1,1]" valueReference="2925" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2927 -->
    <ScalarVariable name="cilium[8].R[19,1,2]" valueReference="2926" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2928 -->
    <ScalarVariable name="cilium[8].R[19,1,3]" valueReference="2927" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2929 -->
    <ScalarVariable name="cilium[8].R[19,2,1]" valueReference="2928" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2930 -->
    <ScalarVariable name="cilium[8].R[19,2,2]" valueReference="2929" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2931 -->
    <ScalarVariable name="cilium[8].R[19,2,3]" valueReference="2930" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2932 -->
    <ScalarVariable name="cilium[8].R[19,3,1]" valueReference="2931" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2933 -->
    <ScalarVariable name="cilium[8].R[19,3,2]" valueReference="2932" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2934 -->
    <ScalarVariable name="cilium[8].R[19,3,3]" valueReference="2933" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2935 -->
    <ScalarVariable name="cilium[8].R[20,1,1]" valueReference="2934" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2936 -->
    <ScalarVariable name="cilium[8].R[20,1,2]" valueReference="2935" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2937 -->
    <ScalarVariable name="cilium[8].R[20,1,3]" valueReference="2936" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2938 -->
    <ScalarVariable name="cilium[8].R[20,2,1]" valueReference="2937" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2939 -->
    <ScalarVariable name="cilium[8].R[20,2,2]" valueReference="2938" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2940 -->
    <ScalarVariable name="cilium[8].R[20,2,3]" valueReference="2939" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2941 -->
    <ScalarVariable name="cilium[8].R[20,3,1]" valueReference="2940" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2942 -->
    <ScalarVariable name="cilium[8].R[20,3,2]" valueReference="2941" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2943 -->
    <ScalarVariable name="cilium[8].R[20,3,3]" valueReference="2942" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2944 -->
    <ScalarVariable name="cilium[8].R[21,1,1]" valueReference="2943" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2945 -->
    <ScalarVariable name="cilium[8].R[21,1,2]" valueReference="2944" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2946 -->
    <ScalarVariable name="cilium[8].R[21,1,3]" valueReference="2945" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2947 -->
    <ScalarVariable name="cilium[8].R[21,2,1]" valueReference="2946" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2948 -->
    <ScalarVariable name="cilium[8].R[21,2,2]" valueReference="2947" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2949 -->
    <ScalarVariable name="cilium[8].R[21,2,3]" valueReference="2948" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2950 -->
    <ScalarVariable name="cilium[8].R[21,3,1]" valueReference="2949" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2951 -->
    <ScalarVariable name="cilium[8].R[21,3,2]" valueReference="2950" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2952 -->
    <ScalarVariable name="cilium[8].R[21,3,3]" valueReference="2951" description="Resistance tensor of the node, R = -dF/dv of cilium 8" causality="input" variability="continuous"><Real unit="N.s/m" start="0.0"/></ScalarVariable>
    <!-- index 2953 -->
    <ScalarVariable name="cilium[8].r[1,1]" valueReference="2952" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2954 -->
    <ScalarVariable name="cilium[8].r[1,2]" valueReference="2953" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2955 -->
    <ScalarVariable name="cilium[8].r[1,3]" valueReference="2954" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2956 -->
    <ScalarVariable name="cilium[8].r[2,1]" valueReference="2955" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2957 -->
    <ScalarVariable name="cilium[8].r[2,2]" valueReference="2956" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2958 -->
    <ScalarVariable name="cilium[8].r[2,3]" valueReference="2957" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2959 -->
    <ScalarVariable name="cilium[8].r[3,1]" valueReference="2958" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2960 -->
    <ScalarVariable name="cilium[8].r[3,2]" valueReference="2959" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2961 -->
    <ScalarVariable name="cilium[8].r[3,3]" valueReference="2960" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2962 -->
    <ScalarVariable name="cilium[8].r[4,1]" valueReference="2961" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2963 -->
    <ScalarVariable name="cilium[8].r[4,2]" valueReference="2962" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2964 -->
    <ScalarVariable name="cilium[8].r[4,3]" valueReference="2963" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2965 -->
    <ScalarVariable name="cilium[8].r[5,1]" valueReference="2964" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2966 -->
    <ScalarVariable name="cilium[8].r[5,2]" valueReference="2965" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2967 -->
    <ScalarVariable name="cilium[8].r[5,3]" valueReference="2966" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2968 -->
    <ScalarVariable name="cilium[8].r[6,1]" valueReference="2967" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2969 -->
    <ScalarVariable name="cilium[8].r[6,2]" valueReference="2968" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2970 -->
    <ScalarVariable name="cilium[8].r[6,3]" valueReference="2969" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2971 -->
    <ScalarVariable name="cilium[8].r[7,1]" valueReference="2970" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2972 -->
    <ScalarVariable name="cilium[8].r[7,2]" valueReference="2971" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2973 -->
    <ScalarVariable name="cilium[8].r[7,3]" valueReference="2972" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2974 -->
    <ScalarVariable name="cilium[8].r[8,1]" valueReference="2973" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2975 -->
    <ScalarVariable name="cilium[8].r[8,2]" valueReference="2974" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2976 -->
    <ScalarVariable name="cilium[8].r[8,3]" valueReference="2975" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2977 -->
    <ScalarVariable name="cilium[8].r[9,1]" valueReference="2976" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2978 -->
    <ScalarVariable name="cilium[8].r[9,2]" valueReference="2977" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2979 -->
    <ScalarVariable name="cilium[8].r[9,3]" valueReference="2978" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2980 -->
    <ScalarVariable name="cilium[8].r[10,1]" valueReference="2979" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2981 -->
    <ScalarVariable name="cilium[8].r[10,2]" valueReference="2980" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2982 -->
    <ScalarVariable name="cilium[8].r[10,3]" valueReference="2981" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2983 -->
    <ScalarVariable name="cilium[8].r[11,1]" valueReference="2982" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2984 -->
    <ScalarVariable name="cilium[8].r[11,2]" valueReference="2983" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2985 -->
    <ScalarVariable name="cilium[8].r[11,3]" valueReference="2984" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2986 -->
    <ScalarVariable name="cilium[8].r[12,1]" valueReference="2985" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2987 -->
    <ScalarVariable name="cilium[8].r[12,2]" valueReference="2986" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2988 -->
    <ScalarVariable name="cilium[8].r[12,3]" valueReference="2987" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2989 -->
    <ScalarVariable name="cilium[8].r[13,1]" valueReference="2988" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2990 -->
    <ScalarVariable name="cilium[8].r[13,2]" valueReference="2989" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2991 -->
    <ScalarVariable name="cilium[8].r[13,3]" valueReference="2990" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2992 -->
    <ScalarVariable name="cilium[8].r[14,1]" valueReference="2991" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2993 -->
    <ScalarVariable name="cilium[8].r[14,2]" valueReference="2992" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2994 -->
    <ScalarVariable name="cilium[8].r[14,3]" valueReference="2993" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2995 -->
    <ScalarVariable name="cilium[8].r[15,1]" valueReference="2994" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2996 -->
    <ScalarVariable name="cilium[8].r[15,2]" valueReference="2995" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2997 -->
    <ScalarVariable name="cilium[8].r[15,3]" valueReference="2996" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2998 -->
    <ScalarVariable name="cilium[8].r[16,1]" valueReference="2997" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 2999 -->
    <ScalarVariable name="cilium[8].r[16,2]" valueReference="2998" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3000 -->
    <ScalarVariable name="cilium[8].r[16,3]" valueReference="2999" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3001 -->
    <ScalarVariable name="cilium[8].r[17,1]" valueReference="3000" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3002 -->
    <ScalarVariable name="cilium[8].r[17,2]" valueReference="3001" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3003 -->
    <ScalarVariable name="cilium[8].r[17,3]" valueReference="3002" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3004 -->
    <ScalarVariable name="cilium[8].r[18,1]" valueReference="3003" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3005 -->
    <ScalarVariable name="cilium[8].r[18,2]" valueReference="3004" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3006 -->
    <ScalarVariable name="cilium[8].r[18,3]" valueReference="3005" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3007 -->
    <ScalarVariable name="cilium[8].r[19,1]" valueReference="3006" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3008 -->
    <ScalarVariable name="cilium[8].r[19,2]" valueReference="3007" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3009 -->
    <ScalarVariable name="cilium[8].r[19,3]" valueReference="3008" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3010 -->
    <ScalarVariable name="cilium[8].r[20,1]" valueReference="3009" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3011 -->
    <ScalarVariable name="cilium[8].r[20,2]" valueReference="3010" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3012 -->
    <ScalarVariable name="cilium[8].r[20,3]" valueReference="3011" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3013 -->
    <ScalarVariable name="cilium[8].r[21,1]" valueReference="3012" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3014 -->
    <ScalarVariable name="cilium[8].r[21,2]" valueReference="3013" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3015 -->
    <ScalarVariable name="cilium[8].r[21,3]" valueReference="3014" description="Node position of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- index 3016 -->
    <ScalarVariable name="cilium[8].v[1,1]" valueReference="3015" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3017 -->
    <ScalarVariable name="cilium[8].v[1,2]" valueReference="3016" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3018 -->
    <ScalarVariable name="cilium[8].v[1,3]" valueReference="3017" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3019 -->
    <ScalarVariable name="cilium[8].v[2,1]" valueReference="3018" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3020 -->
    <ScalarVariable name="cilium[8].v[2,2]" valueReference="3019" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3021 -->
    <ScalarVariable name="cilium[8].v[2,3]" valueReference="3020" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3022 -->
    <ScalarVariable name="cilium[8].v[3,1]" valueReference="3021" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3023 -->
    <ScalarVariable name="cilium[8].v[3,2]" valueReference="3022" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3024 -->
    <ScalarVariable name="cilium[8].v[3,3]" valueReference="3023" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3025 -->
    <ScalarVariable name="cilium[8].v[4,1]" valueReference="3024" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3026 -->
    <ScalarVariable name="cilium[8].v[4,2]" valueReference="3025" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3027 -->
    <ScalarVariable name="cilium[8].v[4,3]" valueReference="3026" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3028 -->
    <ScalarVariable name="cilium[8].v[5,1]" valueReference="3027" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3029 -->
    <ScalarVariable name="cilium[8].v[5,2]" valueReference="3028" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3030 -->
    <ScalarVariable name="cilium[8].v[5,3]" valueReference="3029" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3031 -->
    <ScalarVariable name="cilium[8].v[6,1]" valueReference="3030" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3032 -->
    <ScalarVariable name="cilium[8].v[6,2]" valueReference="3031" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3033 -->
    <ScalarVariable name="cilium[8].v[6,3]" valueReference="3032" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3034 -->
    <ScalarVariable name="cilium[8].v[7,1]" valueReference="3033" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3035 -->
    <ScalarVariable name="cilium[8].v[7,2]" valueReference="3034" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3036 -->
    <ScalarVariable name="cilium[8].v[7,3]" valueReference="3035" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3037 -->
    <ScalarVariable name="cilium[8].v[8,1]" valueReference="3036" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3038 -->
    <ScalarVariable name="cilium[8].v[8,2]" valueReference="3037" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3039 -->
    <ScalarVariable name="cilium[8].v[8,3]" valueReference="3038" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3040 -->
    <ScalarVariable name="cilium[8].v[9,1]" valueReference="3039" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3041 -->
    <ScalarVariable name="cilium[8].v[9,2]" valueReference="3040" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3042 -->
    <ScalarVariable name="cilium[8].v[9,3]" valueReference="3041" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3043 -->
    <ScalarVariable name="cilium[8].v[10,1]" valueReference="3042" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3044 -->
    <ScalarVariable name="cilium[8].v[10,2]" valueReference="3043" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3045 -->
    <ScalarVariable name="cilium[8].v[10,3]" valueReference="3044" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3046 -->
    <ScalarVariable name="cilium[8].v[11,1]" valueReference="3045" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3047 -->
    <ScalarVariable name="cilium[8].v[11,2]" valueReference="3046" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3048 -->
    <ScalarVariable name="cilium[8].v[11,3]" valueReference="3047" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3049 -->
    <ScalarVariable name="cilium[8].v[12,1]" valueReference="3048" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3050 -->
    <ScalarVariable name="cilium[8].v[12,2]" valueReference="3049" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3051 -->
    <ScalarVariable name="cilium[8].v[12,3]" valueReference="3050" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3052 -->
    <ScalarVariable name="cilium[8].v[13,1]" valueReference="3051" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3053 -->
    <ScalarVariable name="cilium[8].v[13,2]" valueReference="3052" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3054 -->
    <ScalarVariable name="cilium[8].v[13,3]" valueReference="3053" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3055 -->
    <ScalarVariable name="cilium[8].v[14,1]" valueReference="3054" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3056 -->
    <ScalarVariable name="cilium[8].v[14,2]" valueReference="3055" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3057 -->
    <ScalarVariable name="cilium[8].v[14,3]" valueReference="3056" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3058 -->
    <ScalarVariable name="cilium[8].v[15,1]" valueReference="3057" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3059 -->
    <ScalarVariable name="cilium[8].v[15,2]" valueReference="3058" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3060 -->
    <ScalarVariable name="cilium[8].v[15,3]" valueReference="3059" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3061 -->
    <ScalarVariable name="cilium[8].v[16,1]" valueReference="3060" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3062 -->
    <ScalarVariable name="cilium[8].v[16,2]" valueReference="3061" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3063 -->
    <ScalarVariable name="cilium[8].v[16,3]" valueReference="3062" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3064 -->
    <ScalarVariable name="cilium[8].v[17,1]" valueReference="3063" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3065 -->
    <ScalarVariable name="cilium[8].v[17,2]" valueReference="3064" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3066 -->
    <ScalarVariable name="cilium[8].v[17,3]" valueReference="3065" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3067 -->
    <ScalarVariable name="cilium[8].v[18,1]" valueReference="3066" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3068 -->
    <ScalarVariable name="cilium[8].v[18,2]" valueReference="3067" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3069 -->
    <ScalarVariable name="cilium[8].v[18,3]" valueReference="3068" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3070 -->
    <ScalarVariable name="cilium[8].v[19,1]" valueReference="3069" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3071 -->
    <ScalarVariable name="cilium[8].v[19,2]" valueReference="3070" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3072 -->
    <ScalarVariable name="cilium[8].v[19,3]" valueReference="3071" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3073 -->
    <ScalarVariable name="cilium[8].v[20,1]" valueReference="3072" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3074 -->
    <ScalarVariable name="cilium[8].v[20,2]" valueReference="3073" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3075 -->
    <ScalarVariable name="cilium[8].v[20,3]" valueReference="3074" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3076 -->
    <ScalarVariable name="cilium[8].v[21,1]" valueReference="3075" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3077 -->
    <ScalarVariable name="cilium[8].v[21,2]" valueReference="3076" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3078 -->
    <ScalarVariable name="cilium[8].v[21,3]" valueReference="3077" description="Node velocity of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 3079 -->
    <ScalarVariable name="cilium[8].phase" valueReference="3078" description="Beat phase omega t - phi, unwrapped of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- index 3080 -->
    <ScalarVariable name="cilium[8].power" valueReference="3079" description="Mechanical power of the active forcing of cilium 8" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 3081 -->
    <ScalarVariable name="phase_adaptation" valueReference="3080" description="Adapt each cilium&apos;s phase after every step to reduce the work of its active moment (paper Section 5, true), or keep the phases fixed (false)" causality="parameter" variability="fixed" initial="exact"><Boolean start="false"/></ScalarVariable>
    <!-- index 3082 -->
    <ScalarVariable name="phase_rule" valueReference="3081" description="Phase adaptation rule: &quot;gradient&quot; (rate-limited gradient flow on the work of the last beat cycle), &quot;paper&quot; (the paper&apos;s update, fixed point at phi = 0) or &quot;load&quot; (the beat speeds up when the active power falls below the isolated cilium&apos;s)" causality="parameter" variability="fixed" initial="exact"><String start="gradient"/></ScalarVariable>
    <!-- index 3083 -->
    <ScalarVariable name="phase_rate" valueReference="3082" description="Rate of the phase rule: the bound on |d phi/dt| of &quot;gradient&quot;, lambda omega of &quot;load&quot;" causality="parameter" variability="fixed" initial="exact"><Real unit="rad/s" min="0.0" start="8.79645943005142"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="1028" dependencies=""/>
      <Unknown index="1029" dependencies=""/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies=""/>
      <Unknown index="1034" dependencies=""/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies=""/>
      <Unknown index="1039" dependencies=""/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies=""/>
      <Unknown index="1043" dependencies=""/>
      <Unknown index="1044" dependencies=""/>
      <Unknown index="1045" dependencies=""/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies=""/>
      <Unknown index="1048" dependencies=""/>
      <Unknown index="1049" dependencies=""/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies=""/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies=""/>
      <Unknown index="1054" dependencies=""/>
      <Unknown index="1055" dependencies=""/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies=""/>
      <Unknown index="1058" dependencies=""/>
      <Unknown index="1059" dependencies=""/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies=""/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies=""/>
      <Unknown index="1064" dependencies=""/>
      <Unknown index="1065" dependencies=""/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies=""/>
      <Unknown index="1068" dependencies=""/>
      <Unknown index="1069" dependencies=""/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies=""/>
      <Unknown index="1072" dependencies=""/>
      <Unknown index="1073" dependencies=""/>
      <Unknown index="1074" dependencies=""/>
      <Unknown index="1075" dependencies=""/>
      <Unknown index="1076" dependencies=""/>
      <Unknown index="1077" dependencies=""/>
      <Unknown index="1078" dependencies=""/>
      <Unknown index="1079" dependencies=""/>
      <Unknown index="1080" dependencies=""/>
      <Unknown index="1081" dependencies=""/>
      <Unknown index="1082" dependencies=""/>
      <Unknown index="1083" dependencies=""/>
      <Unknown index="1084" dependencies=""/>
      <Unknown index="1085" dependencies=""/>
      <Unknown index="1086" dependencies=""/>
      <Unknown index="1087" dependencies=""/>
      <Unknown index="1088" dependencies=""/>
      <Unknown index="1089" dependencies=""/>
      <Unknown index="1090" dependencies=""/>
      <Unknown index="1091" dependencies=""/>
      <Unknown index="1092" dependencies=""/>
      <Unknown index="1093" dependencies=""/>
      <Unknown index="1094" dependencies=""/>
      <Unknown index="1095" dependencies=""/>
      <Unknown index="1096" dependencies=""/>
      <Unknown index="1097" dependencies=""/>
      <Unknown index="1098" dependencies=""/>
      <Unknown index="1099" dependencies=""/>
      <Unknown index="1100" dependencies=""/>
      <Unknown index="1101" dependencies=""/>
      <Unknown index="1102" dependencies=""/>
      <Unknown index="1103" dependencies=""/>
      <Unknown index="1104" dependencies=""/>
      <Unknown index="1105" dependencies=""/>
      <Unknown index="1106" dependencies=""/>
      <Unknown index="1107" dependencies=""/>
      <Unknown index="1108" dependencies=""/>
      <Unknown index="1109" dependencies=""/>
      <Unknown index="1110" dependencies=""/>
      <Unknown index="1111" dependencies=""/>
      <Unknown index="1112" dependencies=""/>
      <Unknown index="1113" dependencies=""/>
      <Unknown index="1114" dependencies=""/>
      <Unknown index="1115" dependencies=""/>
      <Unknown index="1116" dependencies=""/>
      <Unknown index="1117" dependencies=""/>
      <Unknown index="1118" dependencies=""/>
      <Unknown index="1119" dependencies=""/>
      <Unknown index="1120" dependencies=""/>
      <Unknown index="1121" dependencies=""/>
      <Unknown index="1122" dependencies=""/>
      <Unknown index="1123" dependencies=""/>
      <Unknown index="1124" dependencies=""/>
      <Unknown index="1125" dependencies=""/>
      <Unknown index="1126" dependencies=""/>
      <Unknown index="1127" dependencies=""/>
      <Unknown index="1128" dependencies=""/>
      <Unknown index="1129" dependencies=""/>
      <Unknown index="1130" dependencies=""/>
      <Unknown index="1131" dependencies=""/>
      <Unknown index="1132" dependencies=""/>
      <Unknown index="1133" dependencies=""/>
      <Unknown index="1134" dependencies=""/>
      <Unknown index="1135" dependencies=""/>
      <Unknown index="1136" dependencies=""/>
      <Unknown index="1137" dependencies=""/>
      <Unknown index="1138" dependencies=""/>
      <Unknown index="1139" dependencies=""/>
      <Unknown index="1140" dependencies=""/>
      <Unknown index="1141" dependencies=""/>
      <Unknown index="1142" dependencies=""/>
      <Unknown index="1143" dependencies=""/>
      <Unknown index="1144" dependencies=""/>
      <Unknown index="1145" dependencies=""/>
      <Unknown index="1146" dependencies=""/>
      <Unknown index="1147" dependencies=""/>
      <Unknown index="1148" dependencies=""/>
      <Unknown index="1149" dependencies=""/>
      <Unknown index="1150" dependencies=""/>
      <Unknown index="1151" dependencies=""/>
      <Unknown index="1152" dependencies=""/>
      <Unknown index="1153" dependencies=""/>
      <Unknown index="1154" dependencies=""/>
      <Unknown index="1155" dependencies=""/>
      <Unknown index="1413" dependencies=""/>
      <Unknown index="1414" dependencies=""/>
      <Unknown index="1415" dependencies=""/>
      <Unknown index="1416" dependencies=""/>
      <Unknown index="1417" dependencies=""/>
      <Unknown index="1418" dependencies=""/>
      <Unknown index="1419" dependencies=""/>
      <Unknown index="1420" dependencies=""/>
      <Unknown index="1421" dependencies=""/>
      <Unknown index="1422" dependencies=""/>
      <Unknown index="1423" dependencies=""/>
      <Unknown index="1424" dependencies=""/>
      <Unknown index="1425" dependencies=""/>
      <Unknown index="1426" dependencies=""/>
      <Unknown index="1427" dependencies=""/>
      <Unknown index="1428" dependencies=""/>
      <Unknown index="1429" dependencies=""/>
      <Unknown index="1430" dependencies=""/>
      <Unknown index="1431" dependencies=""/>
      <Unknown index="1432" dependencies=""/>
      <Unknown index="1433" dependencies=""/>
      <Unknown index="1434" dependencies=""/>
      <Unknown index="1435" dependencies=""/>
      <Unknown index="1436" dependencies=""/>
      <Unknown index="1437" dependencies=""/>
      <Unknown index="1438" dependencies=""/>
      <Unknown index="1439" dependencies=""/>
      <Unknown index="1440" dependencies=""/>
      <Unknown index="1441" dependencies=""/>
      <Unknown index="1442" dependencies=""/>
      <Unknown index="1443" dependencies=""/>
      <Unknown index="1444" dependencies=""/>
      <Unknown index="1445" dependencies=""/>
      <Unknown index="1446" dependencies=""/>
      <Unknown index="1447" dependencies=""/>
      <Unknown index="1448" dependencies=""/>
      <Unknown index="1449" dependencies=""/>
      <Unknown index="1450" dependencies=""/>
      <Unknown index="1451" dependencies=""/>
      <Unknown index="1452" dependencies=""/>
      <Unknown index="1453" dependencies=""/>
      <Unknown index="1454" dependencies=""/>
      <Unknown index="1455" dependencies=""/>
      <Unknown index="1456" dependencies=""/>
      <Unknown index="1457" dependencies=""/>
      <Unknown index="1458" dependencies=""/>
      <Unknown index="1459" dependencies=""/>
      <Unknown index="1460" dependencies=""/>
      <Unknown index="1461" dependencies=""/>
      <Unknown index="1462" dependencies=""/>
      <Unknown index="1463" dependencies=""/>
      <Unknown index="1464" dependencies=""/>
      <Unknown index="1465" dependencies=""/>
      <Unknown index="1466" dependencies=""/>
      <Unknown index="1467" dependencies=""/>
      <Unknown index="1468" dependencies=""/>
      <Unknown index="1469" dependencies=""/>
      <Unknown index="1470" dependencies=""/>
      <Unknown index="1471" dependencies=""/>
      <Unknown index="1472" dependencies=""/>
      <Unknown index="1473" dependencies=""/>
      <Unknown index="1474" dependencies=""/>
      <Unknown index="1475" dependencies=""/>
      <Unknown index="1476" dependencies=""/>
      <Unknown index="1477" dependencies=""/>
      <Unknown index="1478" dependencies=""/>
      <Unknown index="1479" dependencies=""/>
      <Unknown index="1480" dependencies=""/>
      <Unknown index="1481" dependencies=""/>
      <Unknown index="1482" dependencies=""/>
      <Unknown index="1483" dependencies=""/>
      <Unknown index="1484" dependencies=""/>
      <Unknown index="1485" dependencies=""/>
      <Unknown index="1486" dependencies=""/>
      <Unknown index="1487" dependencies=""/>
      <Unknown index="1488" dependencies=""/>
      <Unknown index="1489" dependencies=""/>
      <Unknown index="1490" dependencies=""/>
      <Unknown index="1491" dependencies=""/>
      <Unknown index="1492" dependencies=""/>
      <Unknown index="1493" dependencies=""/>
      <Unknown index="1494" dependencies=""/>
      <Unknown index="1495" dependencies=""/>
      <Unknown index="1496" dependencies=""/>
      <Unknown index="1497" dependencies=""/>
      <Unknown index="1498" dependencies=""/>
      <Unknown index="1499" dependencies=""/>
      <Unknown index="1500" dependencies=""/>
      <Unknown index="1501" dependencies=""/>
      <Unknown index="1502" dependencies=""/>
      <Unknown index="1503" dependencies=""/>
      <Unknown index="1504" dependencies=""/>
      <Unknown index="1505" dependencies=""/>
      <Unknown index="1506" dependencies=""/>
      <Unknown index="1507" dependencies=""/>
      <Unknown index="1508" dependencies=""/>
      <Unknown index="1509" dependencies=""/>
      <Unknown index="1510" dependencies=""/>
      <Unknown index="1511" dependencies=""/>
      <Unknown index="1512" dependencies=""/>
      <Unknown index="1513" dependencies=""/>
      <Unknown index="1514" dependencies=""/>
      <Unknown index="1515" dependencies=""/>
      <Unknown index="1516" dependencies=""/>
      <Unknown index="1517" dependencies=""/>
      <Unknown index="1518" dependencies=""/>
      <Unknown index="1519" dependencies=""/>
      <Unknown index="1520" dependencies=""/>
      <Unknown index="1521" dependencies=""/>
      <Unknown index="1522" dependencies=""/>
      <Unknown index="1523" dependencies=""/>
      <Unknown index="1524" dependencies=""/>
      <Unknown index="1525" dependencies=""/>
      <Unknown index="1526" dependencies=""/>
      <Unknown index="1527" dependencies=""/>
      <Unknown index="1528" dependencies=""/>
      <Unknown index="1529" dependencies=""/>
      <Unknown index="1530" dependencies=""/>
      <Unknown index="1531" dependencies=""/>
      <Unknown index="1532" dependencies=""/>
      <Unknown index="1533" dependencies=""/>
      <Unknown index="1534" dependencies=""/>
      <Unknown index="1535" dependencies=""/>
      <Unknown index="1536" dependencies=""/>
      <Unknown index="1537" dependencies=""/>
      <Unknown index="1538" dependencies=""/>
      <Unknown index="1539" dependencies=""/>
      <Unknown index="1540" dependencies=""/>
      <Unknown index="1798" dependencies=""/>
      <Unknown index="1799" dependencies=""/>
      <Unknown index="1800" dependencies=""/>
      <Unknown index="1801" dependencies=""/>
      <Unknown index="1802" dependencies=""/>
      <Unknown index="1803" dependencies=""/>
      <Unknown index="1804" dependencies=""/>
      <Unknown index="1805" dependencies=""/>
      <Unknown index="1806" dependencies=""/>
      <Unknown index="1807" dependencies=""/>
      <Unknown index="1808" dependencies=""/>
      <Unknown index="1809" dependencies=""/>
      <Unknown index="1810" dependencies=""/>
      <Unknown index="1811" dependencies=""/>
      <Unknown index="1812" dependencies=""/>
      <Unknown index="1813" dependencies=""/>
      <Unknown index="1814" dependencies=""/>
      <Unknown index="1815" dependencies=""/>
      <Unknown index="1816" dependencies=""/>
      <Unknown index="1817" dependencies=""/>
      <Unknown index="1818" dependencies=""/>
      <Unknown index="1819" dependencies=""/>
      <Unknown index="1820" dependencies=""/>
      <Unknown index="1821" dependencies=""/>
      <Unknown index="1822" dependencies=""/>
      <Unknown index="1823" dependencies=""/>
      <Unknown index="1824" dependencies=""/>
      <Unknown index="1825" dependencies=""/>
      <Unknown index="1826" dependencies=""/>
      <Unknown index="1827" dependencies=""/>
      <Unknown index="1828" dependencies=""/>
      <Unknown index="1829" dependencies=""/>
      <Unknown index="1830" dependencies=""/>
      <Unknown index="1831" dependencies=""/>
      <Unknown index="1832" dependencies=""/>
      <Unknown index="1833" dependencies=""/>
      <Unknown index="1834" dependencies=""/>
      <Unknown index="1835" dependencies=""/>
      <Unknown index="1836" dependencies=""/>
      <Unknown index="1837" dependencies=""/>
      <Unknown index="1838" dependencies=""/>
      <Unknown index="1839" dependencies=""/>
      <Unknown index="1840" dependencies=""/>
      <Unknown index="1841" dependencies=""/>
      <Unknown index="1842" dependencies=""/>
      <Unknown index="1843" dependencies=""/>
      <Unknown index="1844" dependencies=""/>
      <Unknown index="1845" dependencies=""/>
      <Unknown index="1846" dependencies=""/>
      <Unknown index="1847" dependencies=""/>
      <Unknown index="1848" dependencies=""/>
      <Unknown index="1849" dependencies=""/>
      <Unknown index="1850" dependencies=""/>
      <Unknown index="1851" dependencies=""/>
      <Unknown index="1852" dependencies=""/>
      <Unknown index="1853" dependencies=""/>
      <Unknown index="1854" dependencies=""/>
      <Unknown index="1855" dependencies=""/>
      <Unknown index="1856" dependencies=""/>
      <Unknown index="1857" dependencies=""/>
      <Unknown index="1858" dependencies=""/>
      <Unknown index="1859" dependencies=""/>
      <Unknown index="1860" dependencies=""/>
      <Unknown index="1861" dependencies=""/>
      <Unknown index="1862" dependencies=""/>
      <Unknown index="1863" dependencies=""/>
      <Unknown index="1864" dependencies=""/>
      <Unknown index="1865" dependencies=""/>
      <Unknown index="1866" dependencies=""/>
      <Unknown index="1867" dependencies=""/>
      <Unknown index="1868" dependencies=""/>
      <Unknown index="1869" dependencies=""/>
      <Unknown index="1870" dependencies=""/>
      <Unknown index="1871" dependencies=""/>
      <Unknown index="1872" dependencies=""/>
      <Unknown index="1873" dependencies=""/>
      <Unknown index="1874" dependencies=""/>
      <Unknown index="1875" dependencies=""/>
      <Unknown index="1876" dependencies=""/>
      <Unknown index="1877" dependencies=""/>
      <Unknown index="1878" dependencies=""/>
      <Unknown index="1879" dependencies=""/>
      <Unknown index="1880" dependencies=""/>
      <Unknown index="1881" dependencies=""/>
      <Unknown index="1882" dependencies=""/>
      <Unknown index="1883" dependencies=""/>
      <Unknown index="1884" dependencies=""/>
      <Unknown index="1885" dependencies=""/>
      <Unknown index="1886" dependencies=""/>
      <Unknown index="1887" dependencies=""/>
      <Unknown index="1888" dependencies=""/>
      <Unknown index="1889" dependencies=""/>
      <Unknown index="1890" dependencies=""/>
      <Unknown index="1891" dependencies=""/>
      <Unknown index="1892" dependencies=""/>
      <Unknown index="1893" dependencies=""/>
      <Unknown index="1894" dependencies=""/>
      <Unknown index="1895" dependencies=""/>
      <Unknown index="1896" dependencies=""/>
      <Unknown index="1897" dependencies=""/>
      <Unknown index="1898" dependencies=""/>
      <Unknown index="1899" dependencies=""/>
      <Unknown index="1900" dependencies=""/>
      <Unknown index="1901" dependencies=""/>
      <Unknown index="1902" dependencies=""/>
      <Unknown index="1903" dependencies=""/>
      <Unknown index="1904" dependencies=""/>
      <Unknown index="1905" dependencies=""/>
      <Unknown index="1906" dependencies=""/>
      <Unknown index="1907" dependencies=""/>
      <Unknown index="1908" dependencies=""/>
      <Unknown index="1909" dependencies=""/>
      <Unknown index="1910" dependencies=""/>
      <Unknown index="1911" dependencies=""/>
      <Unknown index="1912" dependencies=""/>
      <Unknown index="1913" dependencies=""/>
      <Unknown index="1914" dependencies=""/>
      <Unknown index="1915" dependencies=""/>
      <Unknown index="1916" dependencies=""/>
      <Unknown index="1917" dependencies=""/>
      <Unknown index="1918" dependencies=""/>
      <Unknown index="1919" dependencies=""/>
      <Unknown index="1920" dependencies=""/>
      <Unknown index="1921" dependencies=""/>
      <Unknown index="1922" dependencies=""/>
      <Unknown index="1923" dependencies=""/>
      <Unknown index="1924" dependencies=""/>
      <Unknown index="1925" dependencies=""/>
      <Unknown index="2183" dependencies=""/>
      <Unknown index="2184" dependencies=""/>
      <Unknown index="2185" dependencies=""/>
      <Unknown index="2186" dependencies=""/>
      <Unknown index="2187" dependencies=""/>
      <Unknown index="2188" dependencies=""/>
      <Unknown index="2189" dependencies=""/>
      <Unknown index="2190" dependencies=""/>
      <Unknown index="2191" dependencies=""/>
      <Unknown index="2192" dependencies=""/>
      <Unknown index="2193" dependencies=""/>
      <Unknown index="2194" dependencies=""/>
      <Unknown index="2195" dependencies=""/>
      <Unknown index="2196" dependencies=""/>
      <Unknown index="2197" dependencies=""/>
      <Unknown index="2198" dependencies=""/>
      <Unknown index="2199" dependencies=""/>
      <Unknown index="2200" dependencies=""/>
      <Unknown index="2201" dependencies=""/>
      <Unknown index="2202" dependencies=""/>
      <Unknown index="2203" dependencies=""/>
      <Unknown index="2204" dependencies=""/>
      <Unknown index="2205" dependencies=""/>
      <Unknown index="2206" dependencies=""/>
      <Unknown index="2207" dependencies=""/>
      <Unknown index="2208" dependencies=""/>
      <Unknown index="2209" dependencies=""/>
      <Unknown index="2210" dependencies=""/>
      <Unknown index="2211" dependencies=""/>
      <Unknown index="2212" dependencies=""/>
      <Unknown index="2213" dependencies=""/>
      <Unknown index="2214" dependencies=""/>
      <Unknown index="2215" dependencies=""/>
      <Unknown index="2216" dependencies=""/>
      <Unknown index="2217" dependencies=""/>
      <Unknown index="2218" dependencies=""/>
      <Unknown index="2219" dependencies=""/>
      <Unknown index="2220" dependencies=""/>
      <Unknown index="2221" dependencies=""/>
      <Unknown index="2222" dependencies=""/>
      <Unknown index="2223" dependencies=""/>
      <Unknown index="2224" dependencies=""/>
      <Unknown index="2225" dependencies=""/>
      <Unknown index="2226" dependencies=""/>
      <Unknown index="2227" dependencies=""/>
      <Unknown index="2228" dependencies=""/>
      <Unknown index="2229" dependencies=""/>
      <Unknown index="2230" dependencies=""/>
      <Unknown index="2231" dependencies=""/>
      <Unknown index="2232" dependencies=""/>
      <Unknown index="2233" dependencies=""/>
      <Unknown index="2234" dependencies=""/>
      <Unknown index="2235" dependencies=""/>
      <Unknown index="2236" dependencies=""/>
      <Unknown index="2237" dependencies=""/>
      <Unknown index="2238" dependencies=""/>
      <Unknown index="2239" dependencies=""/>
      <Unknown index="2240" dependencies=""/>
      <Unknown index="2241" dependencies=""/>
      <Unknown index="2242" dependencies=""/>
      <Unknown index="2243" dependencies=""/>
      <Unknown index="2244" dependencies=""/>
      <Unknown index="2245" dependencies=""/>
      <Unknown index="2246" dependencies=""/>
      <Unknown index="2247" dependencies=""/>
      <Unknown index="2248" dependencies=""/>
      <Unknown index="2249" dependencies=""/>
      <Unknown index="2250" dependencies=""/>
      <Unknown index="2251" dependencies=""/>
      <Unknown index="2252" dependencies=""/>
      <Unknown index="2253" dependencies=""/>
      <Unknown index="2254" dependencies=""/>
      <Unknown index="2255" dependencies=""/>
      <Unknown index="2256" dependencies=""/>
      <Unknown index="2257" dependencies=""/>
      <Unknown index="2258" dependencies=""/>
      <Unknown index="2259" dependencies=""/>
      <Unknown index="2260" dependencies=""/>
      <Unknown index="2261" dependencies=""/>
      <Unknown index="2262" dependencies=""/>
      <Unknown index="2263" dependencies=""/>
      <Unknown index="2264" dependencies=""/>
      <Unknown index="2265" dependencies=""/>
      <Unknown index="2266" dependencies=""/>
      <Unknown index="2267" dependencies=""/>
      <Unknown index="2268" dependencies=""/>
      <Unknown index="2269" dependencies=""/>
      <Unknown index="2270" dependencies=""/>
      <Unknown index="2271" dependencies=""/>
      <Unknown index="2272" dependencies=""/>
      <Unknown index="2273" dependencies=""/>
      <Unknown index="2274" dependencies=""/>
      <Unknown index="2275" dependencies=""/>
      <Unknown index="2276" dependencies=""/>
      <Unknown index="2277" dependencies=""/>
      <Unknown index="2278" dependencies=""/>
      <Unknown index="2279" dependencies=""/>
      <Unknown index="2280" dependencies=""/>
      <Unknown index="2281" dependencies=""/>
      <Unknown index="2282" dependencies=""/>
      <Unknown index="2283" dependencies=""/>
      <Unknown index="2284" dependencies=""/>
      <Unknown index="2285" dependencies=""/>
      <Unknown index="2286" dependencies=""/>
      <Unknown index="2287" dependencies=""/>
      <Unknown index="2288" dependencies=""/>
      <Unknown index="2289" dependencies=""/>
      <Unknown index="2290" dependencies=""/>
      <Unknown index="2291" dependencies=""/>
      <Unknown index="2292" dependencies=""/>
      <Unknown index="2293" dependencies=""/>
      <Unknown index="2294" dependencies=""/>
      <Unknown index="2295" dependencies=""/>
      <Unknown index="2296" dependencies=""/>
      <Unknown index="2297" dependencies=""/>
      <Unknown index="2298" dependencies=""/>
      <Unknown index="2299" dependencies=""/>
      <Unknown index="2300" dependencies=""/>
      <Unknown index="2301" dependencies=""/>
      <Unknown index="2302" dependencies=""/>
      <Unknown index="2303" dependencies=""/>
      <Unknown index="2304" dependencies=""/>
      <Unknown index="2305" dependencies=""/>
      <Unknown index="2306" dependencies=""/>
      <Unknown index="2307" dependencies=""/>
      <Unknown index="2308" dependencies=""/>
      <Unknown index="2309" dependencies=""/>
      <Unknown index="2310" dependencies=""/>
      <Unknown index="2568" dependencies=""/>
      <Unknown index="2569" dependencies=""/>
      <Unknown index="2570" dependencies=""/>
      <Unknown index="2571" dependencies=""/>
      <Unknown index="2572" dependencies=""/>
      <Unknown index="2573" dependencies=""/>
      <Unknown index="2574" dependencies=""/>
      <Unknown index="2575" dependencies=""/>
      <Unknown index="2576" dependencies=""/>
      <Unknown index="2577" dependencies=""/>
      <Unknown index="2578" dependencies=""/>
      <Unknown index="2579" dependencies=""/>
      <Unknown index="2580" dependencies=""/>
      <Unknown index="2581" dependencies=""/>
      <Unknown index="2582" dependencies=""/>
      <Unknown index="2583" dependencies=""/>
      <Unknown index="2584" dependencies=""/>
      <Unknown index="2585" dependencies=""/>
      <Unknown index="2586" dependencies=""/>
      <Unknown index="2587" dependencies=""/>
      <Unknown index="2588" dependencies=""/>
      <Unknown index="2589" dependencies=""/>
      <Unknown index="2590" dependencies=""/>
      <Unknown index="2591" dependencies=""/>
      <Unknown index="2592" dependencies=""/>
      <Unknown index="2593" dependencies=""/>
      <Unknown index="2594" dependencies=""/>
      <Unknown index="2595" dependencies=""/>
      <Unknown index="2596" dependencies=""/>
      <Unknown index="2597" dependencies=""/>
      <Unknown index="2598" dependencies=""/>
      <Unknown index="2599" dependencies=""/>
      <Unknown index="2600" dependencies=""/>
      <Unknown index="2601" dependencies=""/>
      <Unknown index="2602" dependencies=""/>
      <Unknown index="2603" dependencies=""/>
      <Unknown index="2604" dependencies=""/>
      <Unknown index="2605" dependencies=""/>
      <Unknown index="2606" dependencies=""/>
      <Unknown index="2607" dependencies=""/>
      <Unknown index="2608" dependencies=""/>
      <Unknown index="2609" dependencies=""/>
      <Unknown index="2610" dependencies=""/>
      <Unknown index="2611" dependencies=""/>
      <Unknown index="2612" dependencies=""/>
      <Unknown index="2613" dependencies=""/>
      <Unknown index="2614" dependencies=""/>
      <Unknown index="2615" dependencies=""/>
      <Unknown index="2616" dependencies=""/>
      <Unknown index="2617" dependencies=""/>
      <Unknown index="2618" dependencies=""/>
      <Unknown index="2619" dependencies=""/>
      <Unknown index="2620" dependencies=""/>
      <Unknown index="2621" dependencies=""/>
      <Unknown index="2622" dependencies=""/>
      <Unknown index="2623" dependencies=""/>
      <Unknown index="2624" dependencies=""/>
      <Unknown index="2625" dependencies=""/>
      <Unknown index="2626" dependencies=""/>
      <Unknown index="2627" dependencies=""/>
      <Unknown index="2628" dependencies=""/>
      <Unknown index="2629" dependencies=""/>
      <Unknown index="2630" dependencies=""/>
      <Unknown index="2631" dependencies=""/>
      <Unknown index="2632" dependencies=""/>
      <Unknown index="2633" dependencies=""/>
      <Unknown index="2634" dependencies=""/>
      <Unknown index="2635" dependencies=""/>
      <Unknown index="2636" dependencies=""/>
      <Unknown index="2637" dependencies=""/>
      <Unknown index="2638" dependencies=""/>
      <Unknown index="2639" dependencies=""/>
      <Unknown index="2640" dependencies=""/>
      <Unknown index="2641" dependencies=""/>
      <Unknown index="2642" dependencies=""/>
      <Unknown index="2643" dependencies=""/>
      <Unknown index="2644" dependencies=""/>
      <Unknown index="2645" dependencies=""/>
      <Unknown index="2646" dependencies=""/>
      <Unknown index="2647" dependencies=""/>
      <Unknown index="2648" dependencies=""/>
      <Unknown index="2649" dependencies=""/>
      <Unknown index="2650" dependencies=""/>
      <Unknown index="2651" dependencies=""/>
      <Unknown index="2652" dependencies=""/>
      <Unknown index="2653" dependencies=""/>
      <Unknown index="2654" dependencies=""/>
      <Unknown index="2655" dependencies=""/>
      <Unknown index="2656" dependencies=""/>
      <Unknown index="2657" dependencies=""/>
      <Unknown index="2658" dependencies=""/>
      <Unknown index="2659" dependencies=""/>
      <Unknown index="2660" dependencies=""/>
      <Unknown index="2661" dependencies=""/>
      <Unknown index="2662" dependencies=""/>
      <Unknown index="2663" dependencies=""/>
      <Unknown index="2664" dependencies=""/>
      <Unknown index="2665" dependencies=""/>
      <Unknown index="2666" dependencies=""/>
      <Unknown index="2667" dependencies=""/>
      <Unknown index="2668" dependencies=""/>
      <Unknown index="2669" dependencies=""/>
      <Unknown index="2670" dependencies=""/>
      <Unknown index="2671" dependencies=""/>
      <Unknown index="2672" dependencies=""/>
      <Unknown index="2673" dependencies=""/>
      <Unknown index="2674" dependencies=""/>
      <Unknown index="2675" dependencies=""/>
      <Unknown index="2676" dependencies=""/>
      <Unknown index="2677" dependencies=""/>
      <Unknown index="2678" dependencies=""/>
      <Unknown index="2679" dependencies=""/>
      <Unknown index="2680" dependencies=""/>
      <Unknown index="2681" dependencies=""/>
      <Unknown index="2682" dependencies=""/>
      <Unknown index="2683" dependencies=""/>
      <Unknown index="2684" dependencies=""/>
      <Unknown index="2685" dependencies=""/>
      <Unknown index="2686" dependencies=""/>
      <Unknown index="2687" dependencies=""/>
      <Unknown index="2688" dependencies=""/>
      <Unknown index="2689" dependencies=""/>
      <Unknown index="2690" dependencies=""/>
      <Unknown index="2691" dependencies=""/>
      <Unknown index="2692" dependencies=""/>
      <Unknown index="2693" dependencies=""/>
      <Unknown index="2694" dependencies=""/>
      <Unknown index="2695" dependencies=""/>
      <Unknown index="2953" dependencies=""/>
      <Unknown index="2954" dependencies=""/>
      <Unknown index="2955" dependencies=""/>
      <Unknown index="2956" dependencies=""/>
      <Unknown index="2957" dependencies=""/>
      <Unknown index="2958" dependencies=""/>
      <Unknown index="2959" dependencies=""/>
      <Unknown index="2960" dependencies=""/>
      <Unknown index="2961" dependencies=""/>
      <Unknown index="2962" dependencies=""/>
      <Unknown index="2963" dependencies=""/>
      <Unknown index="2964" dependencies=""/>
      <Unknown index="2965" dependencies=""/>
      <Unknown index="2966" dependencies=""/>
      <Unknown index="2967" dependencies=""/>
      <Unknown index="2968" dependencies=""/>
      <Unknown index="2969" dependencies=""/>
      <Unknown index="2970" dependencies=""/>
      <Unknown index="2971" dependencies=""/>
      <Unknown index="2972" dependencies=""/>
      <Unknown index="2973" dependencies=""/>
      <Unknown index="2974" dependencies=""/>
      <Unknown index="2975" dependencies=""/>
      <Unknown index="2976" dependencies=""/>
      <Unknown index="2977" dependencies=""/>
      <Unknown index="2978" dependencies=""/>
      <Unknown index="2979" dependencies=""/>
      <Unknown index="2980" dependencies=""/>
      <Unknown index="2981" dependencies=""/>
      <Unknown index="2982" dependencies=""/>
      <Unknown index="2983" dependencies=""/>
      <Unknown index="2984" dependencies=""/>
      <Unknown index="2985" dependencies=""/>
      <Unknown index="2986" dependencies=""/>
      <Unknown index="2987" dependencies=""/>
      <Unknown index="2988" dependencies=""/>
      <Unknown index="2989" dependencies=""/>
      <Unknown index="2990" dependencies=""/>
      <Unknown index="2991" dependencies=""/>
      <Unknown index="2992" dependencies=""/>
      <Unknown index="2993" dependencies=""/>
      <Unknown index="2994" dependencies=""/>
      <Unknown index="2995" dependencies=""/>
      <Unknown index="2996" dependencies=""/>
      <Unknown index="2997" dependencies=""/>
      <Unknown index="2998" dependencies=""/>
      <Unknown index="2999" dependencies=""/>
      <Unknown index="3000" dependencies=""/>
      <Unknown index="3001" dependencies=""/>
      <Unknown index="3002" dependencies=""/>
      <Unknown index="3003" dependencies=""/>
      <Unknown index="3004" dependencies=""/>
      <Unknown index="3005" dependencies=""/>
      <Unknown index="3006" dependencies=""/>
      <Unknown index="3007" dependencies=""/>
      <Unknown index="3008" dependencies=""/>
      <Unknown index="3009" dependencies=""/>
      <Unknown index="3010" dependencies=""/>
      <Unknown index="3011" dependencies=""/>
      <Unknown index="3012" dependencies=""/>
      <Unknown index="3013" dependencies=""/>
      <Unknown index="3014" dependencies=""/>
      <Unknown index="3015" dependencies=""/>
      <Unknown index="3016" dependencies=""/>
      <Unknown index="3017" dependencies=""/>
      <Unknown index="3018" dependencies=""/>
      <Unknown index="3019" dependencies=""/>
      <Unknown index="3020" dependencies=""/>
      <Unknown index="3021" dependencies=""/>
      <Unknown index="3022" dependencies=""/>
      <Unknown index="3023" dependencies=""/>
      <Unknown index="3024" dependencies=""/>
      <Unknown index="3025" dependencies=""/>
      <Unknown index="3026" dependencies=""/>
      <Unknown index="3027" dependencies=""/>
      <Unknown index="3028" dependencies=""/>
      <Unknown index="3029" dependencies=""/>
      <Unknown index="3030" dependencies=""/>
      <Unknown index="3031" dependencies=""/>
      <Unknown index="3032" dependencies=""/>
      <Unknown index="3033" dependencies=""/>
      <Unknown index="3034" dependencies=""/>
      <Unknown index="3035" dependencies=""/>
      <Unknown index="3036" dependencies=""/>
      <Unknown index="3037" dependencies=""/>
      <Unknown index="3038" dependencies=""/>
      <Unknown index="3039" dependencies=""/>
      <Unknown index="3040" dependencies=""/>
      <Unknown index="3041" dependencies=""/>
      <Unknown index="3042" dependencies=""/>
      <Unknown index="3043" dependencies=""/>
      <Unknown index="3044" dependencies=""/>
      <Unknown index="3045" dependencies=""/>
      <Unknown index="3046" dependencies=""/>
      <Unknown index="3047" dependencies=""/>
      <Unknown index="3048" dependencies=""/>
      <Unknown index="3049" dependencies=""/>
      <Unknown index="3050" dependencies=""/>
      <Unknown index="3051" dependencies=""/>
      <Unknown index="3052" dependencies=""/>
      <Unknown index="3053" dependencies=""/>
      <Unknown index="3054" dependencies=""/>
      <Unknown index="3055" dependencies=""/>
      <Unknown index="3056" dependencies=""/>
      <Unknown index="3057" dependencies=""/>
      <Unknown index="3058" dependencies=""/>
      <Unknown index="3059" dependencies=""/>
      <Unknown index="3060" dependencies=""/>
      <Unknown index="3061" dependencies=""/>
      <Unknown index="3062" dependencies=""/>
      <Unknown index="3063" dependencies=""/>
      <Unknown index="3064" dependencies=""/>
      <Unknown index="3065" dependencies=""/>
      <Unknown index="3066" dependencies=""/>
      <Unknown index="3067" dependencies=""/>
      <Unknown index="3068" dependencies=""/>
      <Unknown index="3069" dependencies=""/>
      <Unknown index="3070" dependencies=""/>
      <Unknown index="3071" dependencies=""/>
      <Unknown index="3072" dependencies=""/>
      <Unknown index="3073" dependencies=""/>
      <Unknown index="3074" dependencies=""/>
      <Unknown index="3075" dependencies=""/>
      <Unknown index="3076" dependencies=""/>
      <Unknown index="3077" dependencies=""/>
      <Unknown index="3078" dependencies=""/>
      <Unknown index="3079" dependencies=""/>
      <Unknown index="3080" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
      <Unknown index="1430"/>
      <Unknown index="1431"/>
      <Unknown index="1432"/>
      <Unknown index="1433"/>
      <Unknown index="1434"/>
      <Unknown index="1435"/>
      <Unknown index="1436"/>
      <Unknown index="1437"/>
      <Unknown index="1438"/>
      <Unknown index="1439"/>
      <Unknown index="1440"/>
      <Unknown index="1441"/>
      <Unknown index="1442"/>
      <Unknown index="1443"/>
      <Unknown index="1444"/>
      <Unknown index="1445"/>
      <Unknown index="1446"/>
      <Unknown index="1447"/>
      <Unknown index="1448"/>
      <Unknown index="1449"/>
      <Unknown index="1450"/>
      <Unknown index="1451"/>
      <Unknown index="1452"/>
      <Unknown index="1453"/>
      <Unknown index="1454"/>
      <Unknown index="1455"/>
      <Unknown index="1456"/>
      <Unknown index="1457"/>
      <Unknown index="1458"/>
      <Unknown index="1459"/>
      <Unknown index="1460"/>
      <Unknown index="1461"/>
      <Unknown index="1462"/>
      <Unknown index="1463"/>
      <Unknown index="1464"/>
      <Unknown index="1465"/>
      <Unknown index="1466"/>
      <Unknown index="1467"/>
      <Unknown index="1468"/>
      <Unknown index="1469"/>
      <Unknown index="1470"/>
      <Unknown index="1471"/>
      <Unknown index="1472"/>
      <Unknown index="1473"/>
      <Unknown index="1474"/>
      <Unknown index="1475"/>
      <Unknown index="1476"/>
      <Unknown index="1477"/>
      <Unknown index="1478"/>
      <Unknown index="1479"/>
      <Unknown index="1480"/>
      <Unknown index="1481"/>
      <Unknown index="1482"/>
      <Unknown index="1483"/>
      <Unknown index="1484"/>
      <Unknown index="1485"/>
      <Unknown index="1486"/>
      <Unknown index="1487"/>
      <Unknown index="1488"/>
      <Unknown index="1489"/>
      <Unknown index="1490"/>
      <Unknown index="1491"/>
      <Unknown index="1492"/>
      <Unknown index="1493"/>
      <Unknown index="1494"/>
      <Unknown index="1495"/>
      <Unknown index="1496"/>
      <Unknown index="1497"/>
      <Unknown index="1498"/>
      <Unknown index="1499"/>
      <Unknown index="1500"/>
      <Unknown index="1501"/>
      <Unknown index="1502"/>
      <Unknown index="1503"/>
      <Unknown index="1504"/>
      <Unknown index="1505"/>
      <Unknown index="1506"/>
      <Unknown index="1507"/>
      <Unknown index="1508"/>
      <Unknown index="1509"/>
      <Unknown index="1510"/>
      <Unknown index="1511"/>
      <Unknown index="1512"/>
      <Unknown index="1513"/>
      <Unknown index="1514"/>
      <Unknown index="1515"/>
      <Unknown index="1516"/>
      <Unknown index="1517"/>
      <Unknown index="1518"/>
      <Unknown index="1519"/>
      <Unknown index="1520"/>
      <Unknown index="1521"/>
      <Unknown index="1522"/>
      <Unknown index="1523"/>
      <Unknown index="1524"/>
      <Unknown index="1525"/>
      <Unknown index="1526"/>
      <Unknown index="1527"/>
      <Unknown index="1528"/>
      <Unknown index="1529"/>
      <Unknown index="1530"/>
      <Unknown index="1531"/>
      <Unknown index="1532"/>
      <Unknown index="1533"/>
      <Unknown index="1534"/>
      <Unknown index="1535"/>
      <Unknown index="1536"/>
      <Unknown index="1537"/>
      <Unknown index="1538"/>
      <Unknown index="1539"/>
      <Unknown index="1540"/>
      <Unknown index="1798"/>
      <Unknown index="1799"/>
      <Unknown index="1800"/>
      <Unknown index="1801"/>
      <Unknown index="1802"/>
      <Unknown index="1803"/>
      <Unknown index="1804"/>
      <Unknown index="1805"/>
      <Unknown index="1806"/>
      <Unknown index="1807"/>
      <Unknown index="1808"/>
      <Unknown index="1809"/>
      <Unknown index="1810"/>
      <Unknown index="1811"/>
      <Unknown index="1812"/>
      <Unknown index="1813"/>
      <Unknown index="1814"/>
      <Unknown index="1815"/>
      <Unknown index="1816"/>
      <Unknown index="1817"/>
      <Unknown index="1818"/>
      <Unknown index="1819"/>
      <Unknown index="1820"/>
      <Unknown index="1821"/>
      <Unknown index="1822"/>
      <Unknown index="1823"/>
      <Unknown index="1824"/>
      <Unknown index="1825"/>
      <Unknown index="1826"/>
      <Unknown index="1827"/>
      <Unknown index="1828"/>
      <Unknown index="1829"/>
      <Unknown index="1830"/>
      <Unknown index="1831"/>
      <Unknown index="1832"/>
      <Unknown index="1833"/>
      <Unknown index="1834"/>
      <Unknown index="1835"/>
      <Unknown index="1836"/>
      <Unknown index="1837"/>
      <Unknown index="1838"/>
      <Unknown index="1839"/>
      <Unknown index="1840"/>
      <Unknown index="1841"/>
      <Unknown index="1842"/>
      <Unknown index="1843"/>
      <Unknown index="1844"/>
      <Unknown index="1845"/>
      <Unknown index="1846"/>
      <Unknown index="1847"/>
      <Unknown index="1848"/>
      <Unknown index="1849"/>
      <Unknown index="1850"/>
      <Unknown index="1851"/>
      <Unknown index="1852"/>
      <Unknown index="1853"/>
      <Unknown index="1854"/>
      <Unknown index="1855"/>
      <Unknown index="1856"/>
      <Unknown index="1857"/>
      <Unknown index="1858"/>
      <Unknown index="1859"/>
      <Unknown index="1860"/>
      <Unknown index="1861"/>
      <Unknown index="1862"/>
      <Unknown index="1863"/>
      <Unknown index="1864"/>
      <Unknown index="1865"/>
      <Unknown index="1866"/>
      <Unknown index="1867"/>
      <Unknown index="1868"/>
      <Unknown index="1869"/>
      <Unknown index="1870"/>
      <Unknown index="1871"/>
      <Unknown index="1872"/>
      <Unknown index="1873"/>
      <Unknown index="1874"/>
      <Unknown index="1875"/>
      <Unknown index="1876"/>
      <Unknown index="1877"/>
      <Unknown index="1878"/>
      <Unknown index="1879"/>
      <Unknown index="1880"/>
      <Unknown index="1881"/>
      <Unknown index="1882"/>
      <Unknown index="1883"/>
      <Unknown index="1884"/>
      <Unknown index="1885"/>
      <Unknown index="1886"/>
      <Unknown index="1887"/>
      <Unknown index="1888"/>
      <Unknown index="1889"/>
      <Unknown index="1890"/>
      <Unknown index="1891"/>
      <Unknown index="1892"/>
      <Unknown index="1893"/>
      <Unknown index="1894"/>
      <Unknown index="1895"/>
      <Unknown index="1896"/>
      <Unknown index="1897"/>
      <Unknown index="1898"/>
      <Unknown index="1899"/>
      <Unknown index="1900"/>
      <Unknown index="1901"/>
      <Unknown index="1902"/>
      <Unknown index="1903"/>
      <Unknown index="1904"/>
      <Unknown index="1905"/>
      <Unknown index="1906"/>
      <Unknown index="1907"/>
      <Unknown index="1908"/>
      <Unknown index="1909"/>
      <Unknown index="1910"/>
      <Unknown index="1911"/>
      <Unknown index="1912"/>
      <Unknown index="1913"/>
      <Unknown index="1914"/>
      <Unknown index="1915"/>
      <Unknown index="1916"/>
      <Unknown index="1917"/>
      <Unknown index="1918"/>
      <Unknown index="1919"/>
      <Unknown index="1920"/>
      <Unknown index="1921"/>
      <Unknown index="1922"/>
      <Unknown index="1923"/>
      <Unknown index="1924"/>
      <Unknown index="1925"/>
      <Unknown index="2183"/>
      <Unknown index="2184"/>
      <Unknown index="2185"/>
      <Unknown index="2186"/>
      <Unknown index="2187"/>
      <Unknown index="2188"/>
      <Unknown index="2189"/>
      <Unknown index="2190"/>
      <Unknown index="2191"/>
      <Unknown index="2192"/>
      <Unknown index="2193"/>
      <Unknown index="2194"/>
      <Unknown index="2195"/>
      <Unknown index="2196"/>
      <Unknown index="2197"/>
      <Unknown index="2198"/>
      <Unknown index="2199"/>
      <Unknown index="2200"/>
      <Unknown index="2201"/>
      <Unknown index="2202"/>
      <Unknown index="2203"/>
      <Unknown index="2204"/>
      <Unknown index="2205"/>
      <Unknown index="2206"/>
      <Unknown index="2207"/>
      <Unknown index="2208"/>
      <Unknown index="2209"/>
      <Unknown index="2210"/>
      <Unknown index="2211"/>
      <Unknown index="2212"/>
      <Unknown index="2213"/>
      <Unknown index="2214"/>
      <Unknown index="2215"/>
      <Unknown index="2216"/>
      <Unknown index="2217"/>
      <Unknown index="2218"/>
      <Unknown index="2219"/>
      <Unknown index="2220"/>
      <Unknown index="2221"/>
      <Unknown index="2222"/>
      <Unknown index="2223"/>
      <Unknown index="2224"/>
      <Unknown index="2225"/>
      <Unknown index="2226"/>
      <Unknown index="2227"/>
      <Unknown index="2228"/>
      <Unknown index="2229"/>
      <Unknown index="2230"/>
      <Unknown index="2231"/>
      <Unknown index="2232"/>
      <Unknown index="2233"/>
      <Unknown index="2234"/>
      <Unknown index="2235"/>
      <Unknown index="2236"/>
      <Unknown index="2237"/>
      <Unknown index="2238"/>
      <Unknown index="2239"/>
      <Unknown index="2240"/>
      <Unknown index="2241"/>
      <Unknown index="2242"/>
      <Unknown index="2243"/>
      <Unknown index="2244"/>
      <Unknown index="2245"/>
      <Unknown index="2246"/>
      <Unknown index="2247"/>
      <Unknown index="2248"/>
      <Unknown index="2249"/>
      <Unknown index="2250"/>
      <Unknown index="2251"/>
      <Unknown index="2252"/>
      <Unknown index="2253"/>
      <Unknown index="2254"/>
      <Unknown index="2255"/>
      <Unknown index="2256"/>
      <Unknown index="2257"/>
      <Unknown index="2258"/>
      <Unknown index="2259"/>
      <Unknown index="2260"/>
      <Unknown index="2261"/>
      <Unknown index="2262"/>
      <Unknown index="2263"/>
      <Unknown index="2264"/>
      <Unknown index="2265"/>
      <Unknown index="2266"/>
      <Unknown index="2267"/>
      <Unknown index="2268"/>
      <Unknown index="2269"/>
      <Unknown index="2270"/>
      <Unknown index="2271"/>
      <Unknown index="2272"/>
      <Unknown index="2273"/>
      <Unknown index="2274"/>
      <Unknown index="2275"/>
      <Unknown index="2276"/>
      <Unknown index="2277"/>
      <Unknown index="2278"/>
      <Unknown index="2279"/>
      <Unknown index="2280"/>
      <Unknown index="2281"/>
      <Unknown index="2282"/>
      <Unknown index="2283"/>
      <Unknown index="2284"/>
      <Unknown index="2285"/>
      <Unknown index="2286"/>
      <Unknown index="2287"/>
      <Unknown index="2288"/>
      <Unknown index="2289"/>
      <Unknown index="2290"/>
      <Unknown index="2291"/>
      <Unknown index="2292"/>
      <Unknown index="2293"/>
      <Unknown index="2294"/>
      <Unknown index="2295"/>
      <Unknown index="2296"/>
      <Unknown index="2297"/>
      <Unknown index="2298"/>
      <Unknown index="2299"/>
      <Unknown index="2300"/>
      <Unknown index="2301"/>
      <Unknown index="2302"/>
      <Unknown index="2303"/>
      <Unknown index="2304"/>
      <Unknown index="2305"/>
      <Unknown index="2306"/>
      <Unknown index="2307"/>
      <Unknown index="2308"/>
      <Unknown index="2309"/>
      <Unknown index="2310"/>
      <Unknown index="2568"/>
      <Unknown index="2569"/>
      <Unknown index="2570"/>
      <Unknown index="2571"/>
      <Unknown index="2572"/>
      <Unknown index="2573"/>
      <Unknown index="2574"/>
      <Unknown index="2575"/>
      <Unknown index="2576"/>
      <Unknown index="2577"/>
      <Unknown index="2578"/>
      <Unknown index="2579"/>
      <Unknown index="2580"/>
      <Unknown index="2581"/>
      <Unknown index="2582"/>
      <Unknown index="2583"/>
      <Unknown index="2584"/>
      <Unknown index="2585"/>
      <Unknown index="2586"/>
      <Unknown index="2587"/>
      <Unknown index="2588"/>
      <Unknown index="2589"/>
      <Unknown index="2590"/>
      <Unknown index="2591"/>
      <Unknown index="2592"/>
      <Unknown index="2593"/>
      <Unknown index="2594"/>
      <Unknown index="2595"/>
      <Unknown index="2596"/>
      <Unknown index="2597"/>
      <Unknown index="2598"/>
      <Unknown index="2599"/>
      <Unknown index="2600"/>
      <Unknown index="2601"/>
      <Unknown index="2602"/>
      <Unknown index="2603"/>
      <Unknown index="2604"/>
      <Unknown index="2605"/>
      <Unknown index="2606"/>
      <Unknown index="2607"/>
      <Unknown index="2608"/>
      <Unknown index="2609"/>
      <Unknown index="2610"/>
      <Unknown index="2611"/>
      <Unknown index="2612"/>
      <Unknown index="2613"/>
      <Unknown index="2614"/>
      <Unknown index="2615"/>
      <Unknown index="2616"/>
      <Unknown index="2617"/>
      <Unknown index="2618"/>
      <Unknown index="2619"/>
      <Unknown index="2620"/>
      <Unknown index="2621"/>
      <Unknown index="2622"/>
      <Unknown index="2623"/>
      <Unknown index="2624"/>
      <Unknown index="2625"/>
      <Unknown index="2626"/>
      <Unknown index="2627"/>
      <Unknown index="2628"/>
      <Unknown index="2629"/>
      <Unknown index="2630"/>
      <Unknown index="2631"/>
      <Unknown index="2632"/>
      <Unknown index="2633"/>
      <Unknown index="2634"/>
      <Unknown index="2635"/>
      <Unknown index="2636"/>
      <Unknown index="2637"/>
      <Unknown index="2638"/>
      <Unknown index="2639"/>
      <Unknown index="2640"/>
      <Unknown index="2641"/>
      <Unknown index="2642"/>
      <Unknown index="2643"/>
      <Unknown index="2644"/>
      <Unknown index="2645"/>
      <Unknown index="2646"/>
      <Unknown index="2647"/>
      <Unknown index="2648"/>
      <Unknown index="2649"/>
      <Unknown index="2650"/>
      <Unknown index="2651"/>
      <Unknown index="2652"/>
      <Unknown index="2653"/>
      <Unknown index="2654"/>
      <Unknown index="2655"/>
      <Unknown index="2656"/>
      <Unknown index="2657"/>
      <Unknown index="2658"/>
      <Unknown index="2659"/>
      <Unknown index="2660"/>
      <Unknown index="2661"/>
      <Unknown index="2662"/>
      <Unknown index="2663"/>
      <Unknown index="2664"/>
      <Unknown index="2665"/>
      <Unknown index="2666"/>
      <Unknown index="2667"/>
      <Unknown index="2668"/>
      <Unknown index="2669"/>
      <Unknown index="2670"/>
      <Unknown index="2671"/>
      <Unknown index="2672"/>
      <Unknown index="2673"/>
      <Unknown index="2674"/>
      <Unknown index="2675"/>
      <Unknown index="2676"/>
      <Unknown index="2677"/>
      <Unknown index="2678"/>
      <Unknown index="2679"/>
      <Unknown index="2680"/>
      <Unknown index="2681"/>
      <Unknown index="2682"/>
      <Unknown index="2683"/>
      <Unknown index="2684"/>
      <Unknown index="2685"/>
      <Unknown index="2686"/>
      <Unknown index="2687"/>
      <Unknown index="2688"/>
      <Unknown index="2689"/>
      <Unknown index="2690"/>
      <Unknown index="2691"/>
      <Unknown index="2692"/>
      <Unknown index="2693"/>
      <Unknown index="2694"/>
      <Unknown index="2695"/>
      <Unknown index="2953"/>
      <Unknown index="2954"/>
      <Unknown index="2955"/>
      <Unknown index="2956"/>
      <Unknown index="2957"/>
      <Unknown index="2958"/>
      <Unknown index="2959"/>
      <Unknown index="2960"/>
      <Unknown index="2961"/>
      <Unknown index="2962"/>
      <Unknown index="2963"/>
      <Unknown index="2964"/>
      <Unknown index="2965"/>
      <Unknown index="2966"/>
      <Unknown index="2967"/>
      <Unknown index="2968"/>
      <Unknown index="2969"/>
      <Unknown index="2970"/>
      <Unknown index="2971"/>
      <Unknown index="2972"/>
      <Unknown index="2973"/>
      <Unknown index="2974"/>
      <Unknown index="2975"/>
      <Unknown index="2976"/>
      <Unknown index="2977"/>
      <Unknown index="2978"/>
      <Unknown index="2979"/>
      <Unknown index="2980"/>
      <Unknown index="2981"/>
      <Unknown index="2982"/>
      <Unknown index="2983"/>
      <Unknown index="2984"/>
      <Unknown index="2985"/>
      <Unknown index="2986"/>
      <Unknown index="2987"/>
      <Unknown index="2988"/>
      <Unknown index="2989"/>
      <Unknown index="2990"/>
      <Unknown index="2991"/>
      <Unknown index="2992"/>
      <Unknown index="2993"/>
      <Unknown index="2994"/>
      <Unknown index="2995"/>
      <Unknown index="2996"/>
      <Unknown index="2997"/>
      <Unknown index="2998"/>
      <Unknown index="2999"/>
      <Unknown index="3000"/>
      <Unknown index="3001"/>
      <Unknown index="3002"/>
      <Unknown index="3003"/>
      <Unknown index="3004"/>
      <Unknown index="3005"/>
      <Unknown index="3006"/>
      <Unknown index="3007"/>
      <Unknown index="3008"/>
      <Unknown index="3009"/>
      <Unknown index="3010"/>
      <Unknown index="3011"/>
      <Unknown index="3012"/>
      <Unknown index="3013"/>
      <Unknown index="3014"/>
      <Unknown index="3015"/>
      <Unknown index="3016"/>
      <Unknown index="3017"/>
      <Unknown index="3018"/>
      <Unknown index="3019"/>
      <Unknown index="3020"/>
      <Unknown index="3021"/>
      <Unknown index="3022"/>
      <Unknown index="3023"/>
      <Unknown index="3024"/>
      <Unknown index="3025"/>
      <Unknown index="3026"/>
      <Unknown index="3027"/>
      <Unknown index="3028"/>
      <Unknown index="3029"/>
      <Unknown index="3030"/>
      <Unknown index="3031"/>
      <Unknown index="3032"/>
      <Unknown index="3033"/>
      <Unknown index="3034"/>
      <Unknown index="3035"/>
      <Unknown index="3036"/>
      <Unknown index="3037"/>
      <Unknown index="3038"/>
      <Unknown index="3039"/>
      <Unknown index="3040"/>
      <Unknown index="3041"/>
      <Unknown index="3042"/>
      <Unknown index="3043"/>
      <Unknown index="3044"/>
      <Unknown index="3045"/>
      <Unknown index="3046"/>
      <Unknown index="3047"/>
      <Unknown index="3048"/>
      <Unknown index="3049"/>
      <Unknown index="3050"/>
      <Unknown index="3051"/>
      <Unknown index="3052"/>
      <Unknown index="3053"/>
      <Unknown index="3054"/>
      <Unknown index="3055"/>
      <Unknown index="3056"/>
      <Unknown index="3057"/>
      <Unknown index="3058"/>
      <Unknown index="3059"/>
      <Unknown index="3060"/>
      <Unknown index="3061"/>
      <Unknown index="3062"/>
      <Unknown index="3063"/>
      <Unknown index="3064"/>
      <Unknown index="3065"/>
      <Unknown index="3066"/>
      <Unknown index="3067"/>
      <Unknown index="3068"/>
      <Unknown index="3069"/>
      <Unknown index="3070"/>
      <Unknown index="3071"/>
      <Unknown index="3072"/>
      <Unknown index="3073"/>
      <Unknown index="3074"/>
      <Unknown index="3075"/>
      <Unknown index="3076"/>
      <Unknown index="3077"/>
      <Unknown index="3078"/>
      <Unknown index="3079"/>
      <Unknown index="3080"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
