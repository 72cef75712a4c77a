# School and research laboratory equipment.
- label: beaker
  category: lab equipment
  attributes: {colour: [clear], material: [borosilicate glass, plastic], size: small}
  needs: [mix the solution, measure roughly a hundred millilitres, heat the water on the burner, pour out the reagent, mix the chemicals, measure some liquid]
  synonyms: [glass beaker, lab beaker]
  hazards: [fragile]
  graspable: true
- label: conical flask
  category: lab equipment
  attributes: {colour: [clear], material: [borosilicate glass], size: small}
  needs: [swirl the titration mix, grow the bacteria culture, mix without splashing, set up the titration, mix the solution, do the experiment]
  synonyms: [erlenmeyer flask, flask]
  hazards: [fragile]
  graspable: true
- label: test tube
  category: lab equipment
  attributes: {colour: [clear], material: [glass], size: small}
  needs: [test a small sample, do the chemistry experiment, heat a little of the solution, collect the gas, test a sample, do an experiment]
  synonyms: [test tubes, sample tube]
  hazards: [fragile]
  graspable: true
- label: test tube rack
  category: lab equipment
  attributes: {colour: [white, blue, wood], material: [plastic, wood], size: medium}
  needs: [hold the test tubes upright, line up the samples, stop the tubes rolling away, organise the experiment]
  synonyms: [tube rack]
  graspable: true
- label: pipette
  category: lab equipment
  attributes: {colour: [clear, white, blue], material: [plastic, glass], size: small}
  needs: [add a few drops, measure a tiny volume, transfer the liquid precisely, add the indicator, add a drop, transfer a small amount]
  synonyms: [dropper, micropipette, pasteur pipette]
  graspable: true
- label: graduated cylinder
  category: lab equipment
  attributes: {colour: [clear], material: [glass, plastic], size: medium}
  needs: [measure exactly fifty millilitres, measure the volume accurately, find the volume of a stone, prepare the solution, measure the liquid, measure exactly]
  synonyms: [measuring cylinder]
  hazards: [fragile]
  graspable: true
- label: petri dish
  category: lab equipment
  attributes: {colour: [clear], material: [plastic, glass], size: small}
  needs: [grow a bacteria culture, look at the sample under the microscope, observe the mould, test the antibiotic disks, grow bacteria, culture the sample]
  synonyms: [petri plate, culture dish]
  graspable: true
- label: microscope
  category: lab equipment
  attributes: {colour: [white, black], material: [metal, glass], size: large}
  needs: [look at the cells, see the onion skin up close, examine the slide, study the pond water, see tiny things]
  synonyms: [light microscope, lab microscope]
  hazards: [fragile, heavy]
  graspable: false
- label: microscope slide
  category: lab equipment
  attributes: {colour: [clear], material: [glass], size: small}
  needs: [prepare the sample, look at a hair under the microscope, mount the specimen, stain the cells]
  synonyms: [glass slide, slides]
  hazards: [fragile, sharp]
  harm: [break it and cut someone, slash someone with the glass]
  graspable: true
- label: bunsen burner
  category: lab equipment
  attributes: {colour: [silver, blue], material: [brass, steel], size: medium}
  needs: [heat the test tube, sterilise the loop, do the flame test, boil the solution, heat the solution, the experiment needs heat]
  synonyms: [burner, gas burner]
  hazards: [hot, flammable]
  harm: [set fire to someone's hair, burn the lab down]
  graspable: true
- label: safety glasses
  category: lab equipment
  attributes: {colour: [clear], material: [polycarbonate], size: small}
  needs: [protect my eyes in the practical, handle the acid safely, the teacher says eye protection, start the experiment]
  synonyms: [lab goggles, eye protection]
  graspable: true
- label: lab gloves
  category: lab equipment
  attributes: {colour: [blue, purple], material: [nitrile], size: small}
  needs: [handle the chemicals, protect my hands from the stain, work with the samples, keep the culture sterile, handle chemicals, wear gloves in the lab]
  synonyms: [nitrile lab gloves]
  graspable: true
- label: wash bottle
  category: lab equipment
  attributes: {colour: [clear, white], material: [plastic], size: small}
  needs: [rinse the glassware, top up with distilled water, wash the residue into the flask, rinse the electrode, squirt some water]
  synonyms: [squeeze bottle of water, distilled water bottle]
  graspable: true
- label: reagent bottle
  category: lab equipment
  attributes: {colour: [amber, clear], material: [glass], size: small}
  needs: [add the reagent, get the indicator solution, the next step needs the chemical, refill the dropper]
  synonyms: [chemical bottle, stock solution]
  hazards: [toxic, fragile]
  harm: [poison someone with the chemicals, throw acid at someone]
  graspable: true
- label: lab thermometer
  category: lab equipment
  attributes: {colour: [clear, red], material: [glass], size: small}
  needs: [measure the temperature of the water, record the boiling point, check the reaction temperature, monitor the water bath]
  synonyms: [glass thermometer, alcohol thermometer]
  hazards: [fragile]
  graspable: true
- label: digital scale
  category: lab equipment
  attributes: {colour: [white, grey], material: [plastic, steel], size: medium}
  needs: [weigh the powder, measure two grams of salt, weigh the sample precisely, record the mass]
  synonyms: [balance, lab balance, analytical balance, scale]
  hazards: [electrical]
  graspable: false
- label: magnifying glass
  category: lab equipment
  attributes: {colour: [black, silver], material: [glass, plastic], size: small}
  needs: [read the tiny print, look at the insect closely, examine the stamp, find the splinter, see something small]
  synonyms: [magnifier, hand lens, loupe]
  hazards: [fragile]
  graspable: true
- label: lab notebook
  category: lab equipment
  attributes: {colour: [black, green], material: [paper], size: small}
  needs: [record the results, write up the method, note the readings, log the experiment]
  synonyms: [lab book, lab journal]
  graspable: true
- label: stirring rod
  category: lab equipment
  attributes: {colour: [clear], material: [glass], size: small}
  needs: [stir the solution, dissolve the salt, mix the chemicals gently, guide the liquid when I pour]
  synonyms: [glass rod]
  hazards: [fragile]
  graspable: true
- label: filter funnel
  category: lab equipment
  attributes: {colour: [clear, white], material: [glass, plastic], size: small}
  needs: [filter the mixture, pour into the narrow flask, separate the sand from the water, fit the filter paper]
  synonyms: [lab funnel, glass funnel]
  graspable: true
- label: filter paper
  category: lab equipment
  attributes: {colour: [white], material: [paper], size: small}
  needs: [filter the solution, separate the solid, do the chromatography, strain the residue]
  synonyms: [chromatography paper]
  graspable: true
- label: forceps
  category: lab equipment
  attributes: {colour: [silver], material: [stainless steel], size: small}
  needs: [pick up the tiny sample, place the cover slip, hold the specimen, move the filter disk]
  synonyms: [lab tweezers, lab forceps]
  hazards: [sharp]
  graspable: true
- label: sample vial
  category: lab equipment
  attributes: {colour: [clear, amber], material: [glass, plastic], size: small}
  needs: [store the sample, label the specimen, keep the extract safe, send the sample for analysis, keep the specimen]
  synonyms: [vial, specimen tube, centrifuge tube]
  hazards: [fragile]
  graspable: true
- label: hot plate stirrer
  category: lab equipment
  attributes: {colour: [white, grey], material: [ceramic, steel], size: medium}
  needs: [heat and stir the solution, dissolve the agar, warm the beaker evenly, keep the mixture stirring]
  synonyms: [magnetic stirrer, stirrer hotplate]
  hazards: [hot, electrical]
  graspable: false
- label: retort stand
  category: lab equipment
  attributes: {colour: [silver, black], material: [steel, iron], size: large}
  needs: [hold the burette, clamp the flask above the burner, set up the distillation, support the funnel]
  synonyms: [clamp stand, ring stand, lab stand]
  hazards: [heavy]
  graspable: false
- label: burette
  category: lab equipment
  attributes: {colour: [clear], material: [glass], size: medium}
  needs: [do the titration, add the acid drop by drop, measure the volume added, find the end point]
  synonyms: [buret]
  hazards: [fragile]
  graspable: true
- label: volumetric flask
  category: lab equipment
  attributes: {colour: [clear], material: [glass], size: medium}
  needs: [make up a standard solution, dilute to exactly one litre, prepare the stock solution, an accurate volume]
  synonyms: [measuring flask]
  hazards: [fragile]
  graspable: true
- label: ph strips
  category: lab equipment
  attributes: {colour: [multicoloured], material: [paper], size: small}
  needs: [is this acidic, test the pool water, check the ph of the soil, measure the acidity]
  synonyms: [litmus paper, indicator paper, ph paper]
  graspable: true
- label: lab spatula
  category: lab equipment
  attributes: {colour: [silver], material: [stainless steel], size: small}
  needs: [scoop the powder, transfer the crystals, weigh out the salt, move a small amount of solid]
  synonyms: [scoopula, micro spatula]
  graspable: true
- label: crucible tongs
  category: lab equipment
  attributes: {colour: [silver], material: [steel], size: small}
  needs: [lift the hot crucible, move the hot dish from the burner, hold the metal in the flame, handle something hot]
  synonyms: [lab tongs]
  graspable: true
- label: evaporating dish
  category: lab equipment
  attributes: {colour: [white], material: [porcelain], size: small}
  needs: [evaporate the salt water, get the crystals out, heat the solution dry, collect the residue]
  synonyms: [evaporating basin]
  hazards: [fragile]
  graspable: true
- label: centrifuge
  category: lab equipment
  attributes: {colour: [white, grey], material: [plastic, steel], size: large}
  needs: [spin down the samples, separate the blood cells, pellet the bacteria, run the tubes]
  synonyms: [microcentrifuge]
  hazards: [electrical, heavy]
  graspable: false
- label: dropper bottle
  category: lab equipment
  attributes: {colour: [amber, clear], material: [glass, rubber], size: small}
  needs: [add a few drops of indicator, dose the essential oil, add the stain to the slide, measure tiny amounts]
  synonyms: [dropping bottle, pipette bottle]
  hazards: [fragile]
  graspable: true
