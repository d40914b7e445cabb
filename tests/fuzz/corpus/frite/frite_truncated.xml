<!DOCTYPE FriteDocument>
<document><editor width="100" height="100"><layer name=