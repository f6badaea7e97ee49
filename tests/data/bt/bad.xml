<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Inverter/>
    </Sequence>
  </BehaviorTree>
</root>
