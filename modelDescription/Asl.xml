<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Asl" guid="{01ad4f3c-b993-5bc1-a75b-f755a558d999}" description="Periciliary liquid (14 um deep, 8 x 8 um periodic patch, background 56 x 32 x 32) resolved around 1 cilia (21 nodes each) on body-fitted grids of 8 x 12 x 56 cells by the overset method, quasi-steady; fluid side of the metachron cilia interface" version="0.1.0" generationTool="metachron-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Asl" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages of the model"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (always logged)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard, rejected steps (always logged)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.003" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="cilium[1].r[1,1]" valueReference="0" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="cilium[1].r[1,2]" valueReference="1" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="cilium[1].r[1,3]" valueReference="2" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="cilium[1].r[2,1]" valueReference="3" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="3.5e-7"/></ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="cilium[1].r[2,2]" valueReference="4" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="cilium[1].r[2,3]" valueReference="5" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cilium[1].r[3,1]" valueReference="6" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="7e-7"/></ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="cilium[1].r[3,2]" valueReference="7" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="cilium[1].r[3,3]" valueReference="8" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="cilium[1].r[4,1]" valueReference="9" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="1.05e-6"/></ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="cilium[1].r[4,2]" valueReference="10" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="cilium[1].r[4,3]" valueReference="11" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="cilium[1].r[5,1]" valueReference="12" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="1.4e-6"/></ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="cilium[1].r[5,2]" valueReference="13" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="cilium[1].r[5,3]" valueReference="14" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="cilium[1].r[6,1]" valueReference="15" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="1.7499999999999998e-6"/></ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="cilium[1].r[6,2]" valueReference="16" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="cilium[1].r[6,3]" valueReference="17" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cilium[1].r[7,1]" valueReference="18" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="2.1e-6"/></ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cilium[1].r[7,2]" valueReference="19" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cilium[1].r[7,3]" valueReference="20" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cilium[1].r[8,1]" valueReference="21" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="2.45e-6"/></ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cilium[1].r[8,2]" valueReference="22" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="cilium[1].r[8,3]" valueReference="23" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="cilium[1].r[9,1]" valueReference="24" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="2.8e-6"/></ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="cilium[1].r[9,2]" valueReference="25" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="cilium[1].r[9,3]" valueReference="26" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="cilium[1].r[10,1]" valueReference="27" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="3.15e-6"/></ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cilium[1].r[10,2]" valueReference="28" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="cilium[1].r[10,3]" valueReference="29" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="cilium[1].r[11,1]" valueReference="30" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="3.4999999999999995e-6"/></ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="cilium[1].r[11,2]" valueReference="31" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="cilium[1].r[11,3]" valueReference="32" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="cilium[1].r[12,1]" valueReference="33" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="3.85e-6"/></ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="cilium[1].r[12,2]" valueReference="34" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="cilium[1].r[12,3]" valueReference="35" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="cilium[1].r[13,1]" valueReference="36" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="4.2e-6"/></ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="cilium[1].r[13,2]" valueReference="37" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="cilium[1].r[13,3]" valueReference="38" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="cilium[1].r[14,1]" valueReference="39" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="4.5500000000000005e-6"/></ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="cilium[1].r[14,2]" valueReference="40" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="cilium[1].r[14,3]" valueReference="41" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="cilium[1].r[15,1]" valueReference="42" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="4.9e-6"/></ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="cilium[1].r[15,2]" valueReference="43" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cilium[1].r[15,3]" valueReference="44" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="cilium[1].r[16,1]" valueReference="45" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="5.2500000000000006e-6"/></ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="cilium[1].r[16,2]" valueReference="46" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="cilium[1].r[16,3]" valueReference="47" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="cilium[1].r[17,1]" valueReference="48" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="5.6e-6"/></ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="cilium[1].r[17,2]" valueReference="49" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="cilium[1].r[17,3]" valueReference="50" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="cilium[1].r[18,1]" valueReference="51" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="5.95e-6"/></ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="cilium[1].r[18,2]" valueReference="52" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="cilium[1].r[18,3]" valueReference="53" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="cilium[1].r[19,1]" valueReference="54" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="6.3e-6"/></ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="cilium[1].r[19,2]" valueReference="55" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="cilium[1].r[19,3]" valueReference="56" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="cilium[1].r[20,1]" valueReference="57" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="6.650000000000001e-6"/></ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="cilium[1].r[20,2]" valueReference="58" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="cilium[1].r[20,3]" valueReference="59" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="cilium[1].r[21,1]" valueReference="60" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="6.999999999999999e-6"/></ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="cilium[1].r[21,2]" valueReference="61" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="cilium[1].r[21,3]" valueReference="62" description="Node position of cilium 1" causality="input" variability="continuous"><Real unit="m" start="0.0"/></ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="cilium[1].v[1,1]" valueReference="63" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="cilium[1].v[1,2]" valueReference="64" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="cilium[1].v[1,3]" valueReference="65" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="cilium[1].v[2,1]" valueReference="66" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="cilium[1].v[2,2]" valueReference="67" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="cilium[1].v[2,3]" valueReference="68" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="cilium[1].v[3,1]" valueReference="69" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="cilium[1].v[3,2]" valueReference="70" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="cilium[1].v[3,3]" valueReference="71" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="cilium[1].v[4,1]" valueReference="72" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="cilium[1].v[4,2]" valueReference="73" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="cilium[1].v[4,3]" valueReference="74" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="cilium[1].v[5,1]" valueReference="75" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="cilium[1].v[5,2]" valueReference="76" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="cilium[1].v[5,3]" valueReference="77" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="cilium[1].v[6,1]" valueReference="78" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="cilium[1].v[6,2]" valueReference="79" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="cilium[1].v[6,3]" valueReference="80" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="cilium[1].v[7,1]" valueReference="81" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="cilium[1].v[7,2]" valueReference="82" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="cilium[1].v[7,3]" valueReference="83" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="cilium[1].v[8,1]" valueReference="84" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="cilium[1].v[8,2]" valueReference="85" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="cilium[1].v[8,3]" valueReference="86" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="cilium[1].v[9,1]" valueReference="87" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="cilium[1].v[9,2]" valueReference="88" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="cilium[1].v[9,3]" valueReference="89" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="cilium[1].v[10,1]" valueReference="90" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="cilium[1].v[10,2]" valueReference="91" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="cilium[1].v[10,3]" valueReference="92" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="cilium[1].v[11,1]" valueReference="93" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="cilium[1].v[11,2]" valueReference="94" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="cilium[1].v[11,3]" valueReference="95" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="cilium[1].v[12,1]" valueReference="96" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="cilium[1].v[12,2]" valueReference="97" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="cilium[1].v[12,3]" valueReference="98" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="cilium[1].v[13,1]" valueReference="99" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="cilium[1].v[13,2]" valueReference="100" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="cilium[1].v[13,3]" valueReference="101" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="cilium[1].v[14,1]" valueReference="102" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="cilium[1].v[14,2]" valueReference="103" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="cilium[1].v[14,3]" valueReference="104" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="cilium[1].v[15,1]" valueReference="105" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="cilium[1].v[15,2]" valueReference="106" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="cilium[1].v[15,3]" valueReference="107" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="cilium[1].v[16,1]" valueReference="108" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="cilium[1].v[16,2]" valueReference="109" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="cilium[1].v[16,3]" valueReference="110" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="cilium[1].v[17,1]" valueReference="111" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="cilium[1].v[17,2]" valueReference="112" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="cilium[1].v[17,3]" valueReference="113" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="cilium[1].v[18,1]" valueReference="114" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="cilium[1].v[18,2]" valueReference="115" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="cilium[1].v[18,3]" valueReference="116" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="cilium[1].v[19,1]" valueReference="117" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="cilium[1].v[19,2]" valueReference="118" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="cilium[1].v[19,3]" valueReference="119" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="cilium[1].v[20,1]" valueReference="120" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="cilium[1].v[20,2]" valueReference="121" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="cilium[1].v[20,3]" valueReference="122" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="cilium[1].v[21,1]" valueReference="123" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="cilium[1].v[21,2]" valueReference="124" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="cilium[1].v[21,3]" valueReference="125" description="Node velocity of cilium 1" causality="input" variability="continuous"><Real unit="m/s" start="0.0"/></ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="cilium[1].Frest[1,1]" valueReference="126" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="cilium[1].Frest[1,2]" valueReference="127" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="cilium[1].Frest[1,3]" valueReference="128" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="cilium[1].Frest[2,1]" valueReference="129" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="cilium[1].Frest[2,2]" valueReference="130" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="cilium[1].Frest[2,3]" valueReference="131" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="cilium[1].Frest[3,1]" valueReference="132" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="cilium[1].Frest[3,2]" valueReference="133" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="cilium[1].Frest[3,3]" valueReference="134" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="cilium[1].Frest[4,1]" valueReference="135" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="cilium[1].Frest[4,2]" valueReference="136" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="cilium[1].Frest[4,3]" valueReference="137" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="cilium[1].Frest[5,1]" valueReference="138" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="cilium[1].Frest[5,2]" valueReference="139" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="cilium[1].Frest[5,3]" valueReference="140" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="cilium[1].Frest[6,1]" valueReference="141" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="cilium[1].Frest[6,2]" valueReference="142" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="cilium[1].Frest[6,3]" valueReference="143" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="cilium[1].Frest[7,1]" valueReference="144" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="cilium[1].Frest[7,2]" valueReference="145" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="cilium[1].Frest[7,3]" valueReference="146" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="cilium[1].Frest[8,1]" valueReference="147" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="cilium[1].Frest[8,2]" valueReference="148" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="cilium[1].Frest[8,3]" valueReference="149" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="cilium[1].Frest[9,1]" valueReference="150" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="cilium[1].Frest[9,2]" valueReference="151" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="cilium[1].Frest[9,3]" valueReference="152" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="cilium[1].Frest[10,1]" valueReference="153" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="cilium[1].Frest[10,2]" valueReference="154" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="cilium[1].Frest[10,3]" valueReference="155" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="cilium[1].Frest[11,1]" valueReference="156" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="cilium[1].Frest[11,2]" valueReference="157" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="cilium[1].Frest[11,3]" valueReference="158" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="cilium[1].Frest[12,1]" valueReference="159" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="cilium[1].Frest[12,2]" valueReference="160" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="cilium[1].Frest[12,3]" valueReference="161" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="cilium[1].Frest[13,1]" valueReference="162" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="cilium[1].Frest[13,2]" valueReference="163" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="cilium[1].Frest[13,3]" valueReference="164" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="cilium[1].Frest[14,1]" valueReference="165" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="cilium[1].Frest[14,2]" valueReference="166" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="cilium[1].Frest[14,3]" valueReference="167" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="cilium[1].Frest[15,1]" valueReference="168" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="cilium[1].Frest[15,2]" valueReference="169" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="cilium[1].Frest[15,3]" valueReference="170" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="cilium[1].Frest[16,1]" valueReference="171" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="cilium[1].Frest[16,2]" valueReference="172" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="cilium[1].Frest[16,3]" valueReference="173" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="cilium[1].Frest[17,1]" valueReference="174" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="cilium[1].Frest[17,2]" valueReference="175" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="cilium[1].Frest[17,3]" valueReference="176" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="cilium[1].Frest[18,1]" valueReference="177" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="cilium[1].Frest[18,2]" valueReference="178" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="cilium[1].Frest[18,3]" valueReference="179" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="cilium[1].Frest[19,1]" valueReference="180" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="cilium[1].Frest[19,2]" valueReference="181" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="cilium[1].Frest[19,3]" valueReference="182" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="cilium[1].Frest[20,1]" valueReference="183" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="cilium[1].Frest[20,2]" valueReference="184" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="cilium[1].Frest[20,3]" valueReference="185" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="cilium[1].Frest[21,1]" valueReference="186" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="cilium[1].Frest[21,2]" valueReference="187" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="cilium[1].Frest[21,3]" valueReference="188" description="Hydrodynamic force the node would feel at rest, F + R v of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="cilium[1].R[1,1,1]" valueReference="189" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="cilium[1].R[1,1,2]" valueReference="190" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="cilium[1].R[1,1,3]" valueReference="191" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="cilium[1].R[1,2,1]" valueReference="192" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="cilium[1].R[1,2,2]" valueReference="193" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="cilium[1].R[1,2,3]" valueReference="194" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="cilium[1].R[1,3,1]" valueReference="195" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="cilium[1].R[1,3,2]" valueReference="196" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="cilium[1].R[1,3,3]" valueReference="197" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="cilium[1].R[2,1,1]" valueReference="198" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="cilium[1].R[2,1,2]" valueReference="199" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="cilium[1].R[2,1,3]" valueReference="200" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="cilium[1].R[2,2,1]" valueReference="201" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="cilium[1].R[2,2,2]" valueReference="202" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="cilium[1].R[2,2,3]" valueReference="203" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="cilium[1].R[2,3,1]" valueReference="204" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="cilium[1].R[2,3,2]" valueReference="205" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="cilium[1].R[2,3,3]" valueReference="206" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="cilium[1].R[3,1,1]" valueReference="207" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="cilium[1].R[3,1,2]" valueReference="208" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="cilium[1].R[3,1,3]" valueReference="209" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="cilium[1].R[3,2,1]" valueReference="210" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="cilium[1].R[3,2,2]" valueReference="211" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="cilium[1].R[3,2,3]" valueReference="212" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="cilium[1].R[3,3,1]" valueReference="213" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="cilium[1].R[3,3,2]" valueReference="214" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="cilium[1].R[3,3,3]" valueReference="215" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="cilium[1].R[4,1,1]" valueReference="216" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="cilium[1].R[4,1,2]" valueReference="217" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="cilium[1].R[4,1,3]" valueReference="218" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="cilium[1].R[4,2,1]" valueReference="219" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="cilium[1].R[4,2,2]" valueReference="220" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="cilium[1].R[4,2,3]" valueReference="221" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="cilium[1].R[4,3,1]" valueReference="222" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="cilium[1].R[4,3,2]" valueReference="223" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="cilium[1].R[4,3,3]" valueReference="224" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="cilium[1].R[5,1,1]" valueReference="225" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="cilium[1].R[5,1,2]" valueReference="226" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="cilium[1].R[5,1,3]" valueReference="227" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="cilium[1].R[5,2,1]" valueReference="228" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="cilium[1].R[5,2,2]" valueReference="229" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="cilium[1].R[5,2,3]" valueReference="230" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="cilium[1].R[5,3,1]" valueReference="231" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="cilium[1].R[5,3,2]" valueReference="232" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="cilium[1].R[5,3,3]" valueReference="233" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="cilium[1].R[6,1,1]" valueReference="234" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="cilium[1].R[6,1,2]" valueReference="235" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="cilium[1].R[6,1,3]" valueReference="236" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="cilium[1].R[6,2,1]" valueReference="237" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="cilium[1].R[6,2,2]" valueReference="238" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="cilium[1].R[6,2,3]" valueReference="239" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="cilium[1].R[6,3,1]" valueReference="240" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="cilium[1].R[6,3,2]" valueReference="241" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="cilium[1].R[6,3,3]" valueReference="242" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="cilium[1].R[7,1,1]" valueReference="243" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="cilium[1].R[7,1,2]" valueReference="244" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="cilium[1].R[7,1,3]" valueReference="245" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="cilium[1].R[7,2,1]" valueReference="246" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="cilium[1].R[7,2,2]" valueReference="247" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="cilium[1].R[7,2,3]" valueReference="248" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="cilium[1].R[7,3,1]" valueReference="249" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="cilium[1].R[7,3,2]" valueReference="250" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="cilium[1].R[7,3,3]" valueReference="251" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="cilium[1].R[8,1,1]" valueReference="252" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="cilium[1].R[8,1,2]" valueReference="253" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="cilium[1].R[8,1,3]" valueReference="254" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="cilium[1].R[8,2,1]" valueReference="255" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="cilium[1].R[8,2,2]" valueReference="256" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="cilium[1].R[8,2,3]" valueReference="257" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="cilium[1].R[8,3,1]" valueReference="258" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="cilium[1].R[8,3,2]" valueReference="259" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="cilium[1].R[8,3,3]" valueReference="260" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="cilium[1].R[9,1,1]" valueReference="261" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="cilium[1].R[9,1,2]" valueReference="262" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="cilium[1].R[9,1,3]" valueReference="263" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="cilium[1].R[9,2,1]" valueReference="264" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="cilium[1].R[9,2,2]" valueReference="265" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="cilium[1].R[9,2,3]" valueReference="266" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="cilium[1].R[9,3,1]" valueReference="267" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="cilium[1].R[9,3,2]" valueReference="268" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="cilium[1].R[9,3,3]" valueReference="269" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="cilium[1].R[10,1,1]" valueReference="270" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="cilium[1].R[10,1,2]" valueReference="271" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="cilium[1].R[10,1,3]" valueReference="272" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="cilium[1].R[10,2,1]" valueReference="273" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="cilium[1].R[10,2,2]" valueReference="274" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="cilium[1].R[10,2,3]" valueReference="275" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="cilium[1].R[10,3,1]" valueReference="276" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="cilium[1].R[10,3,2]" valueReference="277" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="cilium[1].R[10,3,3]" valueReference="278" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="cilium[1].R[11,1,1]" valueReference="279" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="cilium[1].R[11,1,2]" valueReference="280" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="cilium[1].R[11,1,3]" valueReference="281" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="cilium[1].R[11,2,1]" valueReference="282" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="cilium[1].R[11,2,2]" valueReference="283" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="cilium[1].R[11,2,3]" valueReference="284" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="cilium[1].R[11,3,1]" valueReference="285" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="cilium[1].R[11,3,2]" valueReference="286" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="cilium[1].R[11,3,3]" valueReference="287" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="cilium[1].R[12,1,1]" valueReference="288" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="cilium[1].R[12,1,2]" valueReference="289" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="cilium[1].R[12,1,3]" valueReference="290" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="cilium[1].R[12,2,1]" valueReference="291" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="cilium[1].R[12,2,2]" valueReference="292" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="cilium[1].R[12,2,3]" valueReference="293" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="cilium[1].R[12,3,1]" valueReference="294" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="cilium[1].R[12,3,2]" valueReference="295" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="cilium[1].R[12,3,3]" valueReference="296" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="cilium[1].R[13,1,1]" valueReference="297" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="cilium[1].R[13,1,2]" valueReference="298" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="cilium[1].R[13,1,3]" valueReference="299" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="cilium[1].R[13,2,1]" valueReference="300" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="cilium[1].R[13,2,2]" valueReference="301" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="cilium[1].R[13,2,3]" valueReference="302" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="cilium[1].R[13,3,1]" valueReference="303" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="cilium[1].R[13,3,2]" valueReference="304" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="cilium[1].R[13,3,3]" valueReference="305" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="cilium[1].R[14,1,1]" valueReference="306" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="cilium[1].R[14,1,2]" valueReference="307" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="cilium[1].R[14,1,3]" valueReference="308" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="cilium[1].R[14,2,1]" valueReference="309" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="cilium[1].R[14,2,2]" valueReference="310" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="cilium[1].R[14,2,3]" valueReference="311" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="cilium[1].R[14,3,1]" valueReference="312" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="cilium[1].R[14,3,2]" valueReference="313" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="cilium[1].R[14,3,3]" valueReference="314" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="cilium[1].R[15,1,1]" valueReference="315" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="cilium[1].R[15,1,2]" valueReference="316" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="cilium[1].R[15,1,3]" valueReference="317" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="cilium[1].R[15,2,1]" valueReference="318" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="cilium[1].R[15,2,2]" valueReference="319" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="cilium[1].R[15,2,3]" valueReference="320" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="cilium[1].R[15,3,1]" valueReference="321" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="cilium[1].R[15,3,2]" valueReference="322" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="cilium[1].R[15,3,3]" valueReference="323" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="cilium[1].R[16,1,1]" valueReference="324" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="cilium[1].R[16,1,2]" valueReference="325" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="cilium[1].R[16,1,3]" valueReference="326" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="cilium[1].R[16,2,1]" valueReference="327" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="cilium[1].R[16,2,2]" valueReference="328" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="cilium[1].R[16,2,3]" valueReference="329" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="cilium[1].R[16,3,1]" valueReference="330" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="cilium[1].R[16,3,2]" valueReference="331" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="cilium[1].R[16,3,3]" valueReference="332" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="cilium[1].R[17,1,1]" valueReference="333" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="cilium[1].R[17,1,2]" valueReference="334" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="cilium[1].R[17,1,3]" valueReference="335" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="cilium[1].R[17,2,1]" valueReference="336" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="cilium[1].R[17,2,2]" valueReference="337" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="cilium[1].R[17,2,3]" valueReference="338" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="cilium[1].R[17,3,1]" valueReference="339" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="cilium[1].R[17,3,2]" valueReference="340" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="cilium[1].R[17,3,3]" valueReference="341" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="cilium[1].R[18,1,1]" valueReference="342" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="cilium[1].R[18,1,2]" valueReference="343" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="cilium[1].R[18,1,3]" valueReference="344" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="cilium[1].R[18,2,1]" valueReference="345" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="cilium[1].R[18,2,2]" valueReference="346" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="cilium[1].R[18,2,3]" valueReference="347" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="cilium[1].R[18,3,1]" valueReference="348" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="cilium[1].R[18,3,2]" valueReference="349" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="cilium[1].R[18,3,3]" valueReference="350" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="cilium[1].R[19,1,1]" valueReference="351" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="cilium[1].R[19,1,2]" valueReference="352" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="cilium[1].R[19,1,3]" valueReference="353" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="cilium[1].R[19,2,1]" valueReference="354" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="cilium[1].R[19,2,2]" valueReference="355" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="cilium[1].R[19,2,3]" valueReference="356" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="cilium[1].R[19,3,1]" valueReference="357" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="cilium[1].R[19,3,2]" valueReference="358" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="cilium[1].R[19,3,3]" valueReference="359" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="cilium[1].R[20,1,1]" valueReference="360" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="cilium[1].R[20,1,2]" valueReference="361" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="cilium[1].R[20,1,3]" valueReference="362" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="cilium[1].R[20,2,1]" valueReference="363" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="cilium[1].R[20,2,2]" valueReference="364" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="cilium[1].R[20,2,3]" valueReference="365" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="cilium[1].R[20,3,1]" valueReference="366" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="cilium[1].R[20,3,2]" valueReference="367" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="cilium[1].R[20,3,3]" valueReference="368" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="cilium[1].R[21,1,1]" valueReference="369" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="cilium[1].R[21,1,2]" valueReference="370" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="cilium[1].R[21,1,3]" valueReference="371" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="cilium[1].R[21,2,1]" valueReference="372" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="cilium[1].R[21,2,2]" valueReference="373" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="cilium[1].R[21,2,3]" valueReference="374" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="cilium[1].R[21,3,1]" valueReference="375" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="cilium[1].R[21,3,2]" valueReference="376" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="cilium[1].R[21,3,3]" valueReference="377" description="Resistance tensor of the node, R = -dF/dv of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N.s/m"/></ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="cilium[1].F[1,1]" valueReference="378" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="cilium[1].F[1,2]" valueReference="379" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="cilium[1].F[1,3]" valueReference="380" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="cilium[1].F[2,1]" valueReference="381" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="cilium[1].F[2,2]" valueReference="382" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="cilium[1].F[2,3]" valueReference="383" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="cilium[1].F[3,1]" valueReference="384" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="cilium[1].F[3,2]" valueReference="385" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="cilium[1].F[3,3]" valueReference="386" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="cilium[1].F[4,1]" valueReference="387" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="cilium[1].F[4,2]" valueReference="388" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="cilium[1].F[4,3]" valueReference="389" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="cilium[1].F[5,1]" valueReference="390" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="cilium[1].F[5,2]" valueReference="391" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="cilium[1].F[5,3]" valueReference="392" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="cilium[1].F[6,1]" valueReference="393" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="cilium[1].F[6,2]" valueReference="394" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="cilium[1].F[6,3]" valueReference="395" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="cilium[1].F[7,1]" valueReference="396" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="cilium[1].F[7,2]" valueReference="397" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="cilium[1].F[7,3]" valueReference="398" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="cilium[1].F[8,1]" valueReference="399" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="cilium[1].F[8,2]" valueReference="400" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="cilium[1].F[8,3]" valueReference="401" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="cilium[1].F[9,1]" valueReference="402" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="cilium[1].F[9,2]" valueReference="403" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="cilium[1].F[9,3]" valueReference="404" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="cilium[1].F[10,1]" valueReference="405" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="cilium[1].F[10,2]" valueReference="406" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="cilium[1].F[10,3]" valueReference="407" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="cilium[1].F[11,1]" valueReference="408" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="cilium[1].F[11,2]" valueReference="409" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="cilium[1].F[11,3]" valueReference="410" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="cilium[1].F[12,1]" valueReference="411" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="cilium[1].F[12,2]" valueReference="412" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="cilium[1].F[12,3]" valueReference="413" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="cilium[1].F[13,1]" valueReference="414" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="cilium[1].F[13,2]" valueReference="415" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="cilium[1].F[13,3]" valueReference="416" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="cilium[1].F[14,1]" valueReference="417" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="cilium[1].F[14,2]" valueReference="418" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="cilium[1].F[14,3]" valueReference="419" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="cilium[1].F[15,1]" valueReference="420" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="cilium[1].F[15,2]" valueReference="421" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="cilium[1].F[15,3]" valueReference="422" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="cilium[1].F[16,1]" valueReference="423" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="cilium[1].F[16,2]" valueReference="424" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="cilium[1].F[16,3]" valueReference="425" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="cilium[1].F[17,1]" valueReference="426" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="cilium[1].F[17,2]" valueReference="427" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="cilium[1].F[17,3]" valueReference="428" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="cilium[1].F[18,1]" valueReference="429" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="cilium[1].F[18,2]" valueReference="430" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="cilium[1].F[18,3]" valueReference="431" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="cilium[1].F[19,1]" valueReference="432" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="cilium[1].F[19,2]" valueReference="433" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="cilium[1].F[19,3]" valueReference="434" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="cilium[1].F[20,1]" valueReference="435" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="cilium[1].F[20,2]" valueReference="436" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="cilium[1].F[20,3]" valueReference="437" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="cilium[1].F[21,1]" valueReference="438" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="cilium[1].F[21,2]" valueReference="439" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="cilium[1].F[21,3]" valueReference="440" description="Hydrodynamic force the fluid exerts on the node of cilium 1" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="implicit_interface" valueReference="441" description="Output the resistance R and Frest = F + R v (true), or R = 0 and Frest = F for the explicit splitting of the paper (false)" causality="parameter" variability="fixed" initial="exact"><Boolean start="true"/></ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="flux_y" valueReference="442" description="Volume flux along +y through a plane y = const of the liquid layer (the volume integral of v_y over the background divided by the patch length L_y)" causality="output" variability="continuous" initial="calculated"><Real unit="m3/s"/></ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="power" valueReference="443" description="Power the cilia put into the liquid (membrane traction times membrane velocity, summed over the cilia)" causality="output" variability="continuous" initial="calculated"><Real unit="W"/></ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="surface_velocity_y" valueReference="444" description="Mean v_y of the top cell layer of the background" causality="output" variability="continuous" initial="calculated"><Real unit="m/s"/></ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="schwarz_iterations" valueReference="445" description="Schwarz iterations of the last solve (a count)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="snapshot_folder" valueReference="446" description="Folder for ParaView snapshots of the background and cilium-grid flow (legacy VTK), made if missing; empty: no snapshots" causality="parameter" variability="fixed" initial="exact"><String start=""/></ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="snapshot_every" valueReference="447" description="Write a snapshot every this many communication steps (at least 1), from step 0" causality="parameter" variability="fixed" initial="exact"><Integer min="1" start="10"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="127" dependencies="1 2 3 64 65 66"/>
      <Unknown index="128" dependencies="1 2 3 64 65 66"/>
      <Unknown index="129" dependencies="1 2 3 64 65 66"/>
      <Unknown index="130" dependencies="4 5 6 67 68 69"/>
      <Unknown index="131" dependencies="4 5 6 67 68 69"/>
      <Unknown index="132" dependencies="4 5 6 67 68 69"/>
      <Unknown index="133" dependencies="7 8 9 70 71 72"/>
      <Unknown index="134" dependencies="7 8 9 70 71 72"/>
      <Unknown index="135" dependencies="7 8 9 70 71 72"/>
      <Unknown index="136" dependencies="10 11 12 73 74 75"/>
      <Unknown index="137" dependencies="10 11 12 73 74 75"/>
      <Unknown index="138" dependencies="10 11 12 73 74 75"/>
      <Unknown index="139" dependencies="13 14 15 76 77 78"/>
      <Unknown index="140" dependencies="13 14 15 76 77 78"/>
      <Unknown index="141" dependencies="13 14 15 76 77 78"/>
      <Unknown index="142" dependencies="16 17 18 79 80 81"/>
      <Unknown index="143" dependencies="16 17 18 79 80 81"/>
      <Unknown index="144" dependencies="16 17 18 79 80 81"/>
      <Unknown index="145" dependencies="19 20 21 82 83 84"/>
      <Unknown index="146" dependencies="19 20 21 82 83 84"/>
      <Unknown index="147" dependencies="19 20 21 82 83 84"/>
      <Unknown index="148" dependencies="22 23 24 85 86 87"/>
      <Unknown index="149" dependencies="22 23 24 85 86 87"/>
      <Unknown index="150" dependencies="22 23 24 85 86 87"/>
      <Unknown index="151" dependencies="25 26 27 88 89 90"/>
      <Unknown index="152" dependencies="25 26 27 88 89 90"/>
      <Unknown index="153" dependencies="25 26 27 88 89 90"/>
      <Unknown index="154" dependencies="28 29 30 91 92 93"/>
      <Unknown index="155" dependencies="28 29 30 91 92 93"/>
      <Unknown index="156" dependencies="28 29 30 91 92 93"/>
      <Unknown index="157" dependencies="31 32 33 94 95 96"/>
      <Unknown index="158" dependencies="31 32 33 94 95 96"/>
      <Unknown index="159" dependencies="31 32 33 94 95 96"/>
      <Unknown index="160" dependencies="34 35 36 97 98 99"/>
      <Unknown index="161" dependencies="34 35 36 97 98 99"/>
      <Unknown index="162" dependencies="34 35 36 97 98 99"/>
      <Unknown index="163" dependencies="37 38 39 100 101 102"/>
      <Unknown index="164" dependencies="37 38 39 100 101 102"/>
      <Unknown index="165" dependencies="37 38 39 100 101 102"/>
      <Unknown index="166" dependencies="40 41 42 103 104 105"/>
      <Unknown index="167" dependencies="40 41 42 103 104 105"/>
      <Unknown index="168" dependencies="40 41 42 103 104 105"/>
      <Unknown index="169" dependencies="43 44 45 106 107 108"/>
      <Unknown index="170" dependencies="43 44 45 106 107 108"/>
      <Unknown index="171" dependencies="43 44 45 106 107 108"/>
      <Unknown index="172" dependencies="46 47 48 109 110 111"/>
      <Unknown index="173" dependencies="46 47 48 109 110 111"/>
      <Unknown index="174" dependencies="46 47 48 109 110 111"/>
      <Unknown index="175" dependencies="49 50 51 112 113 114"/>
      <Unknown index="176" dependencies="49 50 51 112 113 114"/>
      <Unknown index="177" dependencies="49 50 51 112 113 114"/>
      <Unknown index="178" dependencies="52 53 54 115 116 117"/>
      <Unknown index="179" dependencies="52 53 54 115 116 117"/>
      <Unknown index="180" dependencies="52 53 54 115 116 117"/>
      <Unknown index="181" dependencies="55 56 57 118 119 120"/>
      <Unknown index="182" dependencies="55 56 57 118 119 120"/>
      <Unknown index="183" dependencies="55 56 57 118 119 120"/>
      <Unknown index="184" dependencies="58 59 60 121 122 123"/>
      <Unknown index="185" dependencies="58 59 60 121 122 123"/>
      <Unknown index="186" dependencies="58 59 60 121 122 123"/>
      <Unknown index="187" dependencies="61 62 63 124 125 126"/>
      <Unknown index="188" dependencies="61 62 63 124 125 126"/>
      <Unknown index="189" dependencies="61 62 63 124 125 126"/>
      <Unknown index="190" dependencies="1 2 3 64 65 66"/>
      <Unknown index="191" dependencies="1 2 3 64 65 66"/>
      <Unknown index="192" dependencies="1 2 3 64 65 66"/>
      <Unknown index="193" dependencies="1 2 3 64 65 66"/>
      <Unknown index="194" dependencies="1 2 3 64 65 66"/>
      <Unknown index="195" dependencies="1 2 3 64 65 66"/>
      <Unknown index="196" dependencies="1 2 3 64 65 66"/>
      <Unknown index="197" dependencies="1 2 3 64 65 66"/>
      <Unknown index="198" dependencies="1 2 3 64 65 66"/>
      <Unknown index="199" dependencies="4 5 6 67 68 69"/>
      <Unknown index="200" dependencies="4 5 6 67 68 69"/>
      <Unknown index="201" dependencies="4 5 6 67 68 69"/>
      <Unknown index="202" dependencies="4 5 6 67 68 69"/>
      <Unknown index="203" dependencies="4 5 6 67 68 69"/>
      <Unknown index="204" dependencies="4 5 6 67 68 69"/>
      <Unknown index="205" dependencies="4 5 6 67 68 69"/>
      <Unknown index="206" dependencies="4 5 6 67 68 69"/>
      <Unknown index="207" dependencies="4 5 6 67 68 69"/>
      <Unknown index="208" dependencies="7 8 9 70 71 72"/>
      <Unknown index="209" dependencies="7 8 9 70 71 72"/>
      <Unknown index="210" dependencies="7 8 9 70 71 72"/>
      <Unknown index="211" dependencies="7 8 9 70 71 72"/>
      <Unknown index="212" dependencies="7 8 9 70 71 72"/>
      <Unknown index="213" dependencies="7 8 9 70 71 72"/>
      <Unknown index="214" dependencies="7 8 9 70 71 72"/>
      <Unknown index="215" dependencies="7 8 9 70 71 72"/>
      <Unknown index="216" dependencies="7 8 9 70 71 72"/>
      <Unknown index="217" dependencies="10 11 12 73 74 75"/>
      <Unknown index="218" dependencies="10 11 12 73 74 75"/>
      <Unknown index="219" dependencies="10 11 12 73 74 75"/>
      <Unknown index="220" dependencies="10 11 12 73 74 75"/>
      <Unknown index="221" dependencies="10 11 12 73 74 75"/>
      <Unknown index="222" dependencies="10 11 12 73 74 75"/>
      <Unknown index="223" dependencies="10 11 12 73 74 75"/>
      <Unknown index="224" dependencies="10 11 12 73 74 75"/>
      <Unknown index="225" dependencies="10 11 12 73 74 75"/>
      <Unknown index="226" dependencies="13 14 15 76 77 78"/>
      <Unknown index="227" dependencies="13 14 15 76 77 78"/>
      <Unknown index="228" dependencies="13 14 15 76 77 78"/>
      <Unknown index="229" dependencies="13 14 15 76 77 78"/>
      <Unknown index="230" dependencies="13 14 15 76 77 78"/>
      <Unknown index="231" dependencies="13 14 15 76 77 78"/>
      <Unknown index="232" dependencies="13 14 15 76 77 78"/>
      <Unknown index="233" dependencies="13 14 15 76 77 78"/>
      <Unknown index="234" dependencies="13 14 15 76 77 78"/>
      <Unknown index="235" dependencies="16 17 18 79 80 81"/>
      <Unknown index="236" dependencies="16 17 18 79 80 81"/>
      <Unknown index="237" dependencies="16 17 18 79 80 81"/>
      <Unknown index="238" dependencies="16 17 18 79 80 81"/>
      <Unknown index="239" dependencies="16 17 18 79 80 81"/>
      <Unknown index="240" dependencies="16 17 18 79 80 81"/>
      <Unknown index="241" dependencies="16 17 18 79 80 81"/>
      <Unknown index="242" dependencies="16 17 18 79 80 81"/>
      <Unknown index="243" dependencies="16 17 18 79 80 81"/>
      <Unknown index="244" dependencies="19 20 21 82 83 84"/>
      <Unknown index="245" dependencies="19 20 21 82 83 84"/>
      <Unknown index="246" dependencies="19 20 21 82 83 84"/>
      <Unknown index="247" dependencies="19 20 21 82 83 84"/>
      <Unknown index="248" dependencies="19 20 21 82 83 84"/>
      <Unknown index="249" dependencies="19 20 21 82 83 84"/>
      <Unknown index="250" dependencies="19 20 21 82 83 84"/>
      <Unknown index="251" dependencies="19 20 21 82 83 84"/>
      <Unknown index="252" dependencies="19 20 21 82 83 84"/>
      <Unknown index="253" dependencies="22 23 24 85 86 87"/>
      <Unknown index="254" dependencies="22 23 24 85 86 87"/>
      <Unknown index="255" dependencies="22 23 24 85 86 87"/>
      <Unknown index="256" dependencies="22 23 24 85 86 87"/>
      <Unknown index="257" dependencies="22 23 24 85 86 87"/>
      <Unknown index="258" dependencies="22 23 24 85 86 87"/>
      <Unknown index="259" dependencies="22 23 24 85 86 87"/>
      <Unknown index="260" dependencies="22 23 24 85 86 87"/>
      <Unknown index="261" dependencies="22 23 24 85 86 87"/>
      <Unknown index="262" dependencies="25 26 27 88 89 90"/>
      <Unknown index="263" dependencies="25 26 27 88 89 90"/>
      <Unknown index="264" dependencies="25 26 27 88 89 90"/>
      <Unknown index="265" dependencies="25 26 27 88 89 90"/>
      <Unknown index="266" dependencies="25 26 27 88 89 90"/>
      <Unknown index="267" dependencies="25 26 27 88 89 90"/>
      <Unknown index="268" dependencies="25 26 27 88 89 90"/>
      <Unknown index="269" dependencies="25 26 27 88 89 90"/>
      <Unknown index="270" dependencies="25 26 27 88 89 90"/>
      <Unknown index="271" dependencies="28 29 30 91 92 93"/>
      <Unknown index="272" dependencies="28 29 30 91 92 93"/>
      <Unknown index="273" dependencies="28 29 30 91 92 93"/>
      <Unknown index="274" dependencies="28 29 30 91 92 93"/>
      <Unknown index="275" dependencies="28 29 30 91 92 93"/>
      <Unknown index="276" dependencies="28 29 30 91 92 93"/>
      <Unknown index="277" dependencies="28 29 30 91 92 93"/>
      <Unknown index="278" dependencies="28 29 30 91 92 93"/>
      <Unknown index="279" dependencies="28 29 30 91 92 93"/>
      <Unknown index="280" dependencies="31 32 33 94 95 96"/>
      <Unknown index="281" dependencies="31 32 33 94 95 96"/>
      <Unknown index="282" dependencies="31 32 33 94 95 96"/>
      <Unknown index="283" dependencies="31 32 33 94 95 96"/>
      <Unknown index="284" dependencies="31 32 33 94 95 96"/>
      <Unknown index="285" dependencies="31 32 33 94 95 96"/>
      <Unknown index="286" dependencies="31 32 33 94 95 96"/>
      <Unknown index="287" dependencies="31 32 33 94 95 96"/>
      <Unknown index="288" dependencies="31 32 33 94 95 96"/>
      <Unknown index="289" dependencies="34 35 36 97 98 99"/>
      <Unknown index="290" dependencies="34 35 36 97 98 99"/>
      <Unknown index="291" dependencies="34 35 36 97 98 99"/>
      <Unknown index="292" dependencies="34 35 36 97 98 99"/>
      <Unknown index="293" dependencies="34 35 36 97 98 99"/>
      <Unknown index="294" dependencies="34 35 36 97 98 99"/>
      <Unknown index="295" dependencies="34 35 36 97 98 99"/>
      <Unknown index="296" dependencies="34 35 36 97 98 99"/>
      <Unknown index="297" dependencies="34 35 36 97 98 99"/>
      <Unknown index="298" dependencies="37 38 39 100 101 102"/>
      <Unknown index="299" dependencies="37 38 39 100 101 102"/>
      <Unknown index="300" dependencies="37 38 39 100 101 102"/>
      <Unknown index="301" dependencies="37 38 39 100 101 102"/>
      <Unknown index="302" dependencies="37 38 39 100 101 102"/>
      <Unknown index="303" dependencies="37 38 39 100 101 102"/>
      <Unknown index="304" dependencies="37 38 39 100 101 102"/>
      <Unknown index="305" dependencies="37 38 39 100 101 102"/>
      <Unknown index="306" dependencies="37 38 39 100 101 102"/>
      <Unknown index="307" dependencies="40 41 42 103 104 105"/>
      <Unknown index="308" dependencies="40 41 42 103 104 105"/>
      <Unknown index="309" dependencies="40 41 42 103 104 105"/>
      <Unknown index="310" dependencies="40 41 42 103 104 105"/>
      <Unknown index="311" dependencies="40 41 42 103 104 105"/>
      <Unknown index="312" dependencies="40 41 42 103 104 105"/>
      <Unknown index="313" dependencies="40 41 42 103 104 105"/>
      <Unknown index="314" dependencies="40 41 42 103 104 105"/>
      <Unknown index="315" dependencies="40 41 42 103 104 105"/>
      <Unknown index="316" dependencies="43 44 45 106 107 108"/>
      <Unknown index="317" dependencies="43 44 45 106 107 108"/>
      <Unknown index="318" dependencies="43 44 45 106 107 108"/>
      <Unknown index="319" dependencies="43 44 45 106 107 108"/>
      <Unknown index="320" dependencies="43 44 45 106 107 108"/>
      <Unknown index="321" dependencies="43 44 45 106 107 108"/>
      <Unknown index="322" dependencies="43 44 45 106 107 108"/>
      <Unknown index="323" dependencies="43 44 45 106 107 108"/>
      <Unknown index="324" dependencies="43 44 45 106 107 108"/>
      <Unknown index="325" dependencies="46 47 48 109 110 111"/>
      <Unknown index="326" dependencies="46 47 48 109 110 111"/>
      <Unknown index="327" dependencies="46 47 48 109 110 111"/>
      <Unknown index="328" dependencies="46 47 48 109 110 111"/>
      <Unknown index="329" dependencies="46 47 48 109 110 111"/>
      <Unknown index="330" dependencies="46 47 48 109 110 111"/>
      <Unknown index="331" dependencies="46 47 48 109 110 111"/>
      <Unknown index="332" dependencies="46 47 48 109 110 111"/>
      <Unknown index="333" dependencies="46 47 48 109 110 111"/>
      <Unknown index="334" dependencies="49 50 51 112 113 114"/>
      <Unknown index="335" dependencies="49 50 51 112 113 114"/>
      <Unknown index="336" dependencies="49 50 51 112 113 114"/>
      <Unknown index="337" dependencies="49 50 51 112 113 114"/>
      <Unknown index="338" dependencies="49 50 51 112 113 114"/>
      <Unknown index="339" dependencies="49 50 51 112 113 114"/>
      <Unknown index="340" dependencies="49 50 51 112 113 114"/>
      <Unknown index="341" dependencies="49 50 51 112 113 114"/>
      <Unknown index="342" dependencies="49 50 51 112 113 114"/>
      <Unknown index="343" dependencies="52 53 54 115 116 117"/>
      <Unknown index="344" dependencies="52 53 54 115 116 117"/>
      <Unknown index="345" dependencies="52 53 54 115 116 117"/>
      <Unknown index="346" dependencies="52 53 54 115 116 117"/>
      <Unknown index="347" dependencies="52 53 54 115 116 117"/>
      <Unknown index="348" dependencies="52 53 54 115 116 117"/>
      <Unknown index="349" dependencies="52 53 54 115 116 117"/>
      <Unknown index="350" dependencies="52 53 54 115 116 117"/>
      <Unknown index="351" dependencies="52 53 54 115 116 117"/>
      <Unknown index="352" dependencies="55 56 57 118 119 120"/>
      <Unknown index="353" dependencies="55 56 57 118 119 120"/>
      <Unknown index="354" dependencies="55 56 57 118 119 120"/>
      <Unknown index="355" dependencies="55 56 57 118 119 120"/>
      <Unknown index="356" dependencies="55 56 57 118 119 120"/>
      <Unknown index="357" dependencies="55 56 57 118 119 120"/>
      <Unknown index="358" dependencies="55 56 57 118 119 120"/>
      <Unknown index="359" dependencies="55 56 57 118 119 120"/>
      <Unknown index="360" dependencies="55 56 57 118 119 120"/>
      <Unknown index="361" dependencies="58 59 60 121 122 123"/>
      <Unknown index="362" dependencies="58 59 60 121 122 123"/>
      <Unknown index="363" dependencies="58 59 60 121 122 123"/>
      <Unknown index="364" dependencies="58 59 60 121 122 123"/>
      <Unknown index="365" dependencies="58 59 60 121 122 123"/>
      <Unknown index="366" dependencies="58 59 60 121 122 123"/>
      <Unknown index="367" dependencies="58 59 60 121 122 123"/>
      <Unknown index="368" dependencies="58 59 60 121 122 123"/>
      <Unknown index="369" dependencies="58 59 60 121 122 123"/>
      <Unknown index="370" dependencies="61 62 63 124 125 126"/>
      <Unknown index="371" dependencies="61 62 63 124 125 126"/>
      <Unknown index="372" dependencies="61 62 63 124 125 126"/>
      <Unknown index="373" dependencies="61 62 63 124 125 126"/>
      <Unknown index="374" dependencies="61 62 63 124 125 126"/>
      <Unknown index="375" dependencies="61 62 63 124 125 126"/>
      <Unknown index="376" dependencies="61 62 63 124 125 126"/>
      <Unknown index="377" dependencies="61 62 63 124 125 126"/>
      <Unknown index="378" dependencies="61 62 63 124 125 126"/>
      <Unknown index="379" dependencies="1 2 3 64 65 66"/>
      <Unknown index="380" dependencies="1 2 3 64 65 66"/>
      <Unknown index="381" dependencies="1 2 3 64 65 66"/>
      <Unknown index="382" dependencies="4 5 6 67 68 69"/>
      <Unknown index="383" dependencies="4 5 6 67 68 69"/>
      <Unknown index="384" dependencies="4 5 6 67 68 69"/>
      <Unknown index="385" dependencies="7 8 9 70 71 72"/>
      <Unknown index="386" dependencies="7 8 9 70 71 72"/>
      <Unknown index="387" dependencies="7 8 9 70 71 72"/>
      <Unknown index="388" dependencies="10 11 12 73 74 75"/>
      <Unknown index="389" dependencies="10 11 12 73 74 75"/>
      <Unknown index="390" dependencies="10 11 12 73 74 75"/>
      <Unknown index="391" dependencies="13 14 15 76 77 78"/>
      <Unknown index="392" dependencies="13 14 15 76 77 78"/>
      <Unknown index="393" dependencies="13 14 15 76 77 78"/>
      <Unknown index="394" dependencies="16 17 18 79 80 81"/>
      <Unknown index="395" dependencies="16 17 18 79 80 81"/>
      <Unknown index="396" dependencies="16 17 18 79 80 81"/>
      <Unknown index="397" dependencies="19 20 21 82 83 84"/>
      <Unknown index="398" dependencies="19 20 21 82 83 84"/>
      <Unknown index="399" dependencies="19 20 21 82 83 84"/>
      <Unknown index="400" dependencies="22 23 24 85 86 87"/>
      <Unknown index="401" dependencies="22 23 24 85 86 87"/>
      <Unknown index="402" dependencies="22 23 24 85 86 87"/>
      <Unknown index="403" dependencies="25 26 27 88 89 90"/>
      <Unknown index="404" dependencies="25 26 27 88 89 90"/>
      <Unknown index="405" dependencies="25 26 27 88 89 90"/>
      <Unknown index="406" dependencies="28 29 30 91 92 93"/>
      <Unknown index="407" dependencies="28 29 30 91 92 93"/>
      <Unknown index="408" dependencies="28 29 30 91 92 93"/>
      <Unknown index="409" dependencies="31 32 33 94 95 96"/>
      <Unknown index="410" dependencies="31 32 33 94 95 96"/>
      <Unknown index="411" dependencies="31 32 33 94 95 96"/>
      <Unknown index="412" dependencies="34 35 36 97 98 99"/>
      <Unknown index="413" dependencies="34 35 36 97 98 99"/>
      <Unknown index="414" dependencies="34 35 36 97 98 99"/>
      <Unknown index="415" dependencies="37 38 39 100 101 102"/>
      <Unknown index="416" dependencies="37 38 39 100 101 102"/>
      <Unknown index="417" dependencies="37 38 39 100 101 102"/>
      <Unknown index="418" dependencies="40 41 42 103 104 105"/>
      <Unknown index="419" dependencies="40 41 42 103 104 105"/>
      <Unknown index="420" dependencies="40 41 42 103 104 105"/>
      <Unknown index="421" dependencies="43 44 45 106 107 108"/>
      <Unknown index="422" dependencies="43 44 45 106 107 108"/>
      <Unknown index="423" dependencies="43 44 45 106 107 108"/>
      <Unknown index="424" dependencies="46 47 48 109 110 111"/>
      <Unknown index="425" dependencies="46 47 48 109 110 111"/>
      <Unknown index="426" dependencies="46 47 48 109 110 111"/>
      <Unknown index="427" dependencies="49 50 51 112 113 114"/>
      <Unknown index="428" dependencies="49 50 51 112 113 114"/>
      <Unknown index="429" dependencies="49 50 51 112 113 114"/>
      <Unknown index="430" dependencies="52 53 54 115 116 117"/>
      <Unknown index="431" dependencies="52 53 54 115 116 117"/>
      <Unknown index="432" dependencies="52 53 54 115 116 117"/>
      <Unknown index="433" dependencies="55 56 57 118 119 120"/>
      <Unknown index="434" dependencies="55 56 57 118 119 120"/>
      <Unknown index="435" dependencies="55 56 57 118 119 120"/>
      <Unknown index="436" dependencies="58 59 60 121 122 123"/>
      <Unknown index="437" dependencies="58 59 60 121 122 123"/>
      <Unknown index="438" dependencies="58 59 60 121 122 123"/>
      <Unknown index="439" dependencies="61 62 63 124 125 126"/>
      <Unknown index="440" dependencies="61 62 63 124 125 126"/>
      <Unknown index="441" dependencies="61 62 63 124 125 126"/>
      <Unknown index="443" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="445" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="446" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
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
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
