<root BTCPP_format="4">
  <BehaviorTree>
    <Sequence _onSuccess="done := true">
      <Script code="n := 0; mode := 'go'"/>
      <TryCatch catch_on_halt="true">
        <LoopInt queue="1;2;3" value="{v}">
          <Script code="n += v"/>
        </LoopInt>
        <Precondition if="n &gt; 1" else="SKIPPED">
          <Leaf _skipIf="mode != 'go'" _while="n &lt; 10" _post="n += 1"/>
        </Precondition>
        <Script code="caught := true"/>
      </TryCatch>
      <SkipUnlessUpdated entry="{n}"><ScriptCondition code="n &gt;= 6"/></SkipUnlessUpdated>
      <AsyncSequence><Leaf/><UnsetBlackboard key="mode"/></AsyncSequence>
    </Sequence>
  </BehaviorTree>
</root>
