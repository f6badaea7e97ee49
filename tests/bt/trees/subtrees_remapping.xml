<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial style 6: subtrees with every remapping form, and <TreeNodesModel> as Groot2
     saves it (editable flags, port descriptions as text, SubTree port defaults). -->
<root BTCPP_format="4" main_tree_to_execute="Mission">
  <BehaviorTree ID="Mission">
    <Sequence name="mission">
      <Script code="target := 'tower-3'; altitude := 40; height := 15; _secret := 'parent'"/>
      <SubTree ID="Fly" destination="{target}" height="{altitude}" report="{flight_report}"/>
      <SubTree ID="Fly" destination="depot" height="{=}" report="{second_report}"/>
      <SubTree ID="Inspect" _autoremap="true"/>
      <SubTree ID="Land" _autoremap="false"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Fly">
    <Sequence>
      <Script code="report := destination .. '@' .. height"/>
      <FlyTo where="{destination}" how_high="{height}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inspect">
    <Sequence>
      <Script code="inspected := target; _secret := 'child'"/>
      <TakePhoto subject="{target}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Land">
    <Sequence>
      <ScriptCondition code="pad == 'default-pad'"/>
      <Touchdown pad="{pad}"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="FlyTo" editable="true">
      <input_port name="where">where to fly</input_port>
      <input_port name="how_high" default="10">metres above ground</input_port>
    </Action>
    <Action ID="TakePhoto" editable="true"><input_port name="subject"/></Action>
    <Action ID="Touchdown" editable="true"><input_port name="pad"/></Action>
    <SubTree ID="Fly" editable="true">
      <input_port name="destination"/>
      <input_port name="height" default="20"/>
      <output_port name="report"/>
    </SubTree>
    <SubTree ID="Land" editable="true">
      <input_port name="pad" default="default-pad">where to land</input_port>
    </SubTree>
  </TreeNodesModel>
</root>
