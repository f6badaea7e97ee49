<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial style 5: pre- and post-condition attributes instead of extra nodes. -->
<root BTCPP_format="4" main_tree_to_execute="Patrol">
  <BehaviorTree ID="Patrol">
    <Sequence>
      <Script code="attempts := 0; door_open := false; result := 'none'"/>
      <OpenDoor _skipIf="door_open" _onSuccess="door_open := true" _post="attempts += 1"/>
      <Walk _while="door_open" _onSuccess="result := 'walked'" _onFailure="result := 'blocked'"
            _onHalted="result := 'halted'"/>
      <Photograph _failureIf="attempts &gt; 3" _successIf="result == 'skip-photo'"/>
    </Sequence>
  </BehaviorTree>
</root>
