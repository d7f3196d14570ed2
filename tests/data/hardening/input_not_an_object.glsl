/* fxnode{"inputs":[0]}*/
//--- instance
