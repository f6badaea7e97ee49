<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial style 2: the same kind of tree in the explicit spelling (<Action ID=...>). -->
<root BTCPP_format="4" main_tree_to_execute="FetchParcel">
  <BehaviorTree ID="FetchParcel">
    <Control ID="Sequence" name="fetch">
      <Condition ID="IsDockFree" name="dock_free"/>
      <Action ID="ApproachDock" name="approach"/>
      <Control ID="Fallback" name="grab_or_retry">
        <Action ID="GrabParcel" name="grab"/>
        <Decorator ID="RetryUntilSuccessful" num_attempts="2">
          <Action ID="RegripParcel" name="regrip"/>
        </Decorator>
      </Control>
      <Decorator ID="Inverter">
        <Condition ID="IsParcelDamaged" name="damaged"/>
      </Decorator>
    </Control>
  </BehaviorTree>
</root>
