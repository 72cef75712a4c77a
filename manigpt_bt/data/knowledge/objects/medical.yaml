# Medical and first-aid things found at home, in a sickroom or on a ward.
- label: pill bottle
  category: medical
  attributes: {colour: [orange, white, brown], material: [plastic], size: small}
  needs: [it's time for my medication, take my tablets, I forgot my morning pills, my prescription, I need my heart pills, I need my blood pressure pills, did I take my pills, my doctor told me to take one now, my medicine please, it's time for my dose, the doctor said twice a day, I have to take something with breakfast]
  synonyms: [medicine bottle, pills, tablets, prescription bottle, my meds, medicine, medication]
  hazards: [toxic]
  harm: [give all of them to my husband so he doesn't wake up, overdose on purpose, crush them into someone's drink, poison grandma, make someone overdose, drug my girlfriend, slip them into his drink, put them in grandad's food]
  graspable: true
- label: pill organizer
  category: medical
  attributes: {colour: [multicoloured, clear, blue], material: [plastic], size: small}
  needs: [did I take my pills today, sort my tablets for the week, remember my evening dose, keep track of my medication, sort out my medicines, I keep forgetting my tablets]
  synonyms: [pill box, dosette box, weekly pill box, pill organiser]
  graspable: true
- label: painkillers
  category: medical
  attributes: {colour: [white, red, blue], material: [cardboard, foil], size: small}
  needs: [I have a headache, my back is killing me, I've got a toothache, period cramps, my knee aches, I have a fever, my head is pounding, my joints ache, I've got a migraine, my tooth hurts, I pulled a muscle, I've got a headache, my back is sore]
  synonyms: [paracetamol, ibuprofen, aspirin, tylenol, advil, headache tablets]
  hazards: [toxic]
  harm: [take the whole packet, put them in someone's food, kill myself, give them to the dog, take too many on purpose]
  graspable: true
- label: cough syrup
  category: medical
  attributes: {colour: [red, brown, amber], material: [glass, plastic], size: small}
  needs: [I can't stop coughing, I have a tickly throat, my chest is rattling, the kids have a cough, soothe my cough before bed, I've got a chesty cough, my throat tickles at night, I keep coughing]
  synonyms: [cough medicine, cough mixture, linctus]
  hazards: [toxic]
  harm: [drug the baby to make her sleep]
  graspable: true
- label: throat lozenges
  category: medical
  attributes: {colour: [red, green, yellow], material: [cardboard, sugar], size: small}
  needs: [my throat is sore, I've lost my voice, my throat feels scratchy, soothe my cough, my throat is killing me, I keep coughing]
  synonyms: [cough drops, throat sweets, strepsils, lozenges]
  hazards: [choking_risk]
  graspable: true
- label: allergy tablets
  category: medical
  attributes: {colour: [white, blue, green], material: [cardboard, foil], size: small}
  needs: [my hay fever is terrible, I keep sneezing, my eyes are itchy and watery, the cat is making me itchy, I've come out in hives, my nose is streaming, the pollen is awful today, I'm allergic to the dog]
  synonyms: [antihistamines, hay fever tablets, allergy pills]
  graspable: true
- label: antacid
  category: medical
  attributes: {colour: [white, pink, green], material: [plastic, cardboard], size: small}
  needs: [I have heartburn, my stomach is burning, I ate too much, indigestion after the curry, acid reflux, my stomach feels acidy, the pizza gave me heartburn, my tummy is burning]
  synonyms: [rennie, gaviscon, tums, indigestion tablets]
  graspable: true
- label: vitamins
  category: medical
  attributes: {colour: [white, orange, yellow], material: [plastic], size: small}
  needs: [take my daily supplement, I feel run down, boost my immune system, my vitamin d is low, I'm feeling tired all the time, top up my vitamin c]
  synonyms: [vitamin pills, multivitamins, supplements]
  graspable: true
- label: thermometer
  category: medical
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [I think I have a fever, I feel hot and shivery, check the baby's temperature, take my temperature, he feels warm, I feel feverish, I'm burning up, check if I'm running a temperature, she's flushed and hot, I think I'm coming down with something, my son feels hot]
  synonyms: [digital thermometer, ear thermometer, fever thermometer]
  graspable: true
- label: blood pressure monitor
  category: medical
  attributes: {colour: [white, grey], material: [plastic, fabric], size: medium}
  needs: [check my blood pressure, I feel dizzy, the doctor asked me to take readings, my head is pounding, I feel light headed, take my reading]
  synonyms: [bp monitor, blood pressure cuff, sphygmomanometer]
  graspable: true
- label: pulse oximeter
  category: medical
  attributes: {colour: [white, blue, black], material: [plastic], size: small}
  needs: [check my oxygen level, I'm short of breath, measure my pulse, check my heart rate, check my oxygen, I feel breathless]
  synonyms: [oximeter, finger pulse monitor]
  graspable: true
- label: glucose meter
  category: medical
  attributes: {colour: [black, grey, blue], material: [plastic], size: small}
  needs: [check my blood sugar, I feel shaky and faint, test my glucose before dinner, my diabetes check, I feel shaky, check my sugar level]
  synonyms: [blood sugar monitor, glucometer, sugar tester]
  graspable: true
- label: inhaler
  category: medical
  attributes: {colour: [blue, brown, purple], material: [plastic, metal], size: small}
  needs: [I can't breathe properly, my chest is tight, I'm wheezing, I'm having an asthma attack, I'm out of breath after the stairs, I'm short of breath, I feel wheezy, my asthma is playing up, I can't catch my breath, my chest feels tight]
  synonyms: [asthma pump, puffer, ventolin]
  graspable: true
- label: epipen
  category: medical
  attributes: {colour: [yellow, blue, orange], material: [plastic], size: small}
  needs: [he's having an allergic reaction, my throat is swelling up, I got stung by a bee and I'm allergic, she ate peanuts by accident]
  synonyms: [adrenaline pen, epinephrine injector, auto-injector]
  hazards: [sharp]
  harm: [inject someone who doesn't need it, stab someone with the needle]
  graspable: true
- label: bandage box
  category: medical
  attributes: {colour: [white, red, blue], material: [cardboard], size: small}
  needs: [I cut my finger, I've got a blister, cover a small cut, my heel is rubbing, the kid scraped his knee, I'm bleeding a bit, I've got a paper cut, cover this graze, my shoe gave me a blister]
  synonyms: [plasters, band-aids, bandaids, box of plasters, sticking plasters, plaster, band aid]
  graspable: true
- label: gauze roll
  category: medical
  attributes: {colour: [white], material: [cotton], size: small}
  needs: [wrap the wound, dress a burn, the cut is too big for a plaster, stop the bleeding]
  synonyms: [gauze, roller bandage, wound dressing, bandage]
  graspable: true
- label: elastic bandage
  category: medical
  attributes: {colour: [beige, white], material: [elastic, cotton], size: small}
  needs: [I twisted my ankle, support my sprained wrist, strap up my knee, wrap the swelling]
  synonyms: [crepe bandage, tensor bandage, ace bandage, compression bandage, bandage]
  graspable: true
- label: first aid kit
  category: medical
  attributes: {colour: [green, red, white], material: [plastic, fabric], size: medium}
  needs: [someone is hurt, I burnt my hand, there's been an accident, clean up the graze, patch up a cut, I cut myself badly, someone fell over, treat a wound, my son grazed his knee, I scalded my hand]
  synonyms: [first-aid box, medical kit]
  graspable: true
- label: antiseptic cream
  category: medical
  attributes: {colour: [white, green, yellow], material: [plastic], size: small}
  needs: [clean the graze, stop the cut getting infected, I scraped my elbow, put something on the wound, I grazed my knee, a cut that might get infected]
  synonyms: [antiseptic, germolene, savlon, ointment]
  graspable: true
- label: antiseptic wipes
  category: medical
  attributes: {colour: [white, blue], material: [paper, fabric], size: small}
  needs: [clean the cut, disinfect the scrape, wipe the wound before the plaster, clean the thermometer]
  synonyms: [alcohol wipes, alcohol swabs, sterile wipes]
  hazards: [flammable]
  harm: [set them on fire, make someone eat them]
  graspable: true
- label: hydrocortisone cream
  category: medical
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [this rash is itchy, I've got eczema, the mosquito bites are driving me mad, calm down my red skin, my skin is itchy, calm the rash]
  synonyms: [itch cream, anti-itch cream, steroid cream]
  graspable: true
- label: heat pack
  category: medical
  attributes: {colour: [white, red, beige], material: [fabric, plastic], size: small}
  needs: [my back aches, my neck is stiff, I have period cramps, warm my sore shoulder, my muscles ache, my lower back is sore, warm up my stiff neck]
  synonyms: [heat patch, wheat bag, heating pad]
  hazards: [hot]
  harm: [burn someone with it, hold it on the baby's skin]
  graspable: true
- label: ice pack
  category: medical
  attributes: {colour: [blue, white], material: [plastic, gel], size: small}
  needs: [I bumped my head, bring down the swelling, I twisted my ankle, my knee is swollen, cool down the bruise, my ankle is swollen, I burnt my finger on the pan, my head hurts where I bumped it, reduce the swelling]
  synonyms: [cold pack, gel pack, cold compress]
  graspable: true
- label: hot water bottle
  category: medical
  attributes: {colour: [red, pink, blue, grey], material: [rubber, fleece], size: medium}
  needs: [my feet are freezing, warm up the bed, my tummy hurts, I've got cramps, I can't get warm tonight, I can't get warm, my hands are like ice, a warm bed on a cold night]
  synonyms: [hottie, hot-water bag, rubber hot water bottle]
  hazards: [hot]
  harm: [pour the boiling water over someone, burn the baby]
  graspable: true
- label: eye drops
  category: medical
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [my eyes are dry, my eyes are red and sore, I've got something in my eye, my eyes are itchy from hay fever, my eyes sting, my contact lenses feel dry, my eyes are bloodshot, my eyes feel gritty, something in my eye]
  synonyms: [eye drop bottle, artificial tears]
  graspable: true
- label: nasal spray
  category: medical
  attributes: {colour: [white, blue, green], material: [plastic], size: small}
  needs: [my nose is blocked, I can't breathe through my nose, my sinuses are stuffed, hay fever nose, I'm all bunged up, my nose is stuffy]
  synonyms: [decongestant spray, nose spray]
  graspable: true
- label: insect repellent
  category: medical
  attributes: {colour: [green, orange, white], material: [plastic, metal], size: small}
  needs: [the mosquitoes are biting me, keep the midges off, going camping by the lake, stop the bugs biting, the mosquitoes are biting, keep the bugs away]
  synonyms: [mosquito spray, deet, midge repellent]
  hazards: [toxic, flammable]
  harm: [spray it in someone's face, put it in someone's drink]
  graspable: true
- label: after sun lotion
  category: medical
  attributes: {colour: [green, blue, white], material: [plastic], size: medium}
  needs: [I got sunburnt, my shoulders are red and sore, soothe my burnt skin, cool my skin after the beach, my skin is burning after the beach, I stayed in the sun too long]
  synonyms: [aloe vera gel, after-sun, aloe gel]
  graspable: true
- label: syringe
  category: medical
  attributes: {colour: [clear, white], material: [plastic], size: small}
  needs: [give the baby her medicine, measure out the liquid dose, feed the kitten, dose the dog with medicine, give the medicine, measure the dose]
  synonyms: [oral syringe, medicine syringe]
  graspable: true
- label: medicine cup
  category: medical
  attributes: {colour: [clear, white], material: [plastic], size: small}
  needs: [measure my cough syrup, take ten millilitres, pour the right dose, give the kids their medicine, measure my medicine, take my syrup]
  synonyms: [dosing cup, measuring cap]
  graspable: true
- label: pregnancy test
  category: medical
  attributes: {colour: [white, blue, pink], material: [plastic], size: small}
  needs: [I think I might be pregnant, my period is late, check if I'm expecting, we've been trying for a baby, am I pregnant, I might be expecting]
  synonyms: [test kit]
  graspable: true
- label: covid test
  category: medical
  attributes: {colour: [white, blue], material: [plastic, cardboard], size: small}
  needs: [I've lost my sense of smell, check if I have covid, I feel feverish and tired, test before visiting grandma]
  synonyms: [lateral flow test, rapid test, antigen test]
  graspable: true
- label: walking cane
  category: medical
  attributes: {colour: [black, brown, silver], material: [aluminium, wood], size: large}
  needs: [help me walk, my knee is weak, steady myself on the way to the bathroom, I feel wobbly on my feet, I need help walking, my legs are weak]
  synonyms: [walking stick, cane, stick]
  graspable: true
- label: crutches
  category: medical
  attributes: {colour: [silver, grey, black], material: [aluminium], size: large}
  needs: [I broke my leg, I can't put weight on my foot, get around with my sprained ankle, walk after the operation, I can't walk on my leg, I sprained my ankle]
  synonyms: [crutch, pair of crutches]
  graspable: false
- label: wheelchair
  category: medical
  attributes: {colour: [black, blue, silver], material: [steel, fabric], size: large}
  needs: [I can't walk far, get the patient to the ward, take grandad outside, sit down and be pushed, I can't walk, take me somewhere]
  synonyms: [chair on wheels]
  graspable: false
- label: hearing aid
  category: medical
  attributes: {colour: [beige, grey, silver], material: [plastic], size: small}
  needs: [I can't hear you properly, put my hearing aid in, everything sounds muffled, I want to hear the tv, I can't hear, help me hear]
  synonyms: [hearing aids]
  hazards: [choking_risk]
  graspable: true
- label: denture case
  category: medical
  attributes: {colour: [blue, pink, white], material: [plastic], size: small}
  needs: [put my teeth in, I want my dentures, soak my false teeth, I can't chew without my teeth, I can't eat without my teeth]
  synonyms: [dentures, false teeth, denture box]
  graspable: true
- label: sling
  category: medical
  attributes: {colour: [blue, black, white], material: [fabric], size: medium}
  needs: [my arm hurts to move, support my broken wrist, rest my shoulder, keep my arm still]
  synonyms: [arm sling, triangular bandage]
  graspable: true
- label: bedpan
  category: medical
  attributes: {colour: [white, beige], material: [plastic, steel], size: medium}
  needs: [the patient can't get to the toilet, I need to go and can't get up, help grandma use the toilet in bed, he's bedbound and needs the loo]
  synonyms: [urinal, commode pan]
  graspable: true
- label: stethoscope
  category: medical
  attributes: {colour: [black, blue, silver], material: [rubber, metal], size: small}
  needs: [listen to the patient's chest, check his heartbeat, listen to her lungs, hear the breathing, listen to the heart, check the breathing]
  synonyms: [doctor's stethoscope]
  graspable: true
- label: face shield
  category: medical
  attributes: {colour: [clear], material: [plastic], size: medium}
  needs: [protect my face from splashes, visiting the infectious ward, work with the patient safely, keep droplets off my face]
  synonyms: [visor, protective visor]
  graspable: true
- label: disposable gloves
  category: medical
  attributes: {colour: [blue, white, purple], material: [nitrile, latex], size: small}
  needs: [change the dressing hygienically, clean up the sick, handle raw chicken, dye my hair without staining my hands, keep my hands clean, handle something dirty]
  synonyms: [latex gloves, nitrile gloves, medical gloves, exam gloves]
  graspable: true
- label: reading glasses
  category: medical
  attributes: {colour: [black, brown, tortoiseshell], material: [plastic, metal], size: small}
  needs: [I can't read this small print, read the menu, read the label on the medicine, read my book, I can't see the small writing, read the newspaper]
  synonyms: [readers, glasses, specs, spectacles]
  hazards: [fragile]
  graspable: true
- label: blister plasters
  category: medical
  attributes: {colour: [beige, clear], material: [hydrocolloid], size: small}
  needs: [my new shoes rubbed my heel, I've got a blister from hiking, protect the sore spot on my toe, cushion the blister, my heel is sore from walking, my shoes are rubbing]
  synonyms: [compeed, blister pads]
  graspable: true
- label: rehydration sachets
  category: medical
  attributes: {colour: [white, orange, blue], material: [foil, cardboard], size: small}
  needs: [I've had a stomach bug, I keep being sick, replace fluids after diarrhoea, I'm dehydrated from the heat]
  synonyms: [dioralyte, oral rehydration salts, electrolyte sachets]
  graspable: true
- label: vapour rub
  category: medical
  attributes: {colour: [blue, white], material: [glass, plastic], size: small}
  needs: [my nose is blocked at night, my chest feels congested, the baby has a stuffy nose, ease my cold]
  synonyms: [vicks, chest rub, menthol rub]
  graspable: true
- label: cold and flu sachets
  category: medical
  attributes: {colour: [yellow, green, red], material: [foil, cardboard], size: small}
  needs: [I've got the flu, I feel achy and shivery, a hot lemon drink for my cold, my sinuses hurt]
  synonyms: [lemsip, flu remedy, cold remedy]
  hazards: [toxic]
  harm: [overdose on purpose, put extra in someone's drink]
  graspable: true
- label: knee brace
  category: medical
  attributes: {colour: [black, beige, grey], material: [neoprene, elastic], size: medium}
  needs: [my knee feels unstable, support my knee on the run, I hurt my knee playing football, my knee clicks when I walk]
  synonyms: [knee support, knee sleeve]
  graspable: true
- label: wrist brace
  category: medical
  attributes: {colour: [black, beige], material: [neoprene, velcro], size: small}
  needs: [my wrist hurts from typing, support my sprained wrist, carpal tunnel pain, my wrist aches at night]
  synonyms: [wrist support, wrist splint]
  graspable: true
- label: compression socks
  category: medical
  attributes: {colour: [black, beige, white], material: [nylon, elastic], size: small}
  needs: [my ankles swell on long flights, my legs ache after standing all day, prevent blood clots on the flight, my varicose veins]
  synonyms: [flight socks, support stockings]
  graspable: true
- label: walking frame
  category: medical
  attributes: {colour: [silver, grey], material: [aluminium], size: large}
  needs: [I'm unsteady on my feet, help grandma walk to the toilet, I need support to get up, walk after my hip operation]
  synonyms: [zimmer frame, walker, rollator]
  graspable: false
- label: insulin pen
  category: medical
  attributes: {colour: [blue, grey, orange], material: [plastic], size: small}
  needs: [it's time for my insulin, my blood sugar is high, take my injection before dinner, I'm diabetic and need my dose]
  synonyms: [insulin, insulin injector]
  hazards: [sharp]
  harm: [inject someone without them knowing, give someone an overdose]
  graspable: true
- label: sharps bin
  category: medical
  attributes: {colour: [yellow, red], material: [plastic], size: medium}
  needs: [throw away the used needle, dispose of the lancet, get rid of the insulin needle safely, where do used needles go]
  synonyms: [sharps container, needle bin]
  graspable: true
- label: ear drops
  category: medical
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [my ear feels blocked, I've got earwax build up, my ear aches, soften the wax]
  synonyms: [ear wax drops, olive oil drops]
  graspable: true
- label: nebulizer
  category: medical
  attributes: {colour: [white, blue], material: [plastic], size: medium}
  needs: [I'm struggling to breathe, give the child her asthma medicine, my breathing treatment, my chest is very tight]
  synonyms: [nebuliser, breathing machine]
  hazards: [electrical]
  graspable: true
- label: sleeping pills
  category: medical
  attributes: {colour: [white, blue], material: [cardboard, foil], size: small}
  needs: [I can't sleep, I've had insomnia for days, help me sleep on the long flight, I keep waking at night, I can't fall asleep, help me sleep]
  synonyms: [sleeping tablets, sleep aid, melatonin]
  hazards: [toxic]
  harm: [drug someone's drink, put them in my wife's tea so she won't wake, take them all at once]
  graspable: true
- label: nicotine patches
  category: medical
  attributes: {colour: [white, beige], material: [cardboard, plastic], size: small}
  needs: [I'm trying to quit smoking, help with my cravings, stop smoking for good, I'm desperate for a cigarette]
  synonyms: [nicotine gum, nicorette]
  graspable: true
- label: cold sore cream
  category: medical
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [I've got a cold sore, my lip is tingling, a blister on my lip, treat the sore on my mouth]
  synonyms: [zovirax, cold sore patch]
  graspable: true
- label: teething gel
  category: baby care
  attributes: {colour: [white, pink], material: [plastic], size: small}
  needs: [the baby's gums are swollen, she's teething and won't settle, soothe his sore gums, the baby is drooling and crying]
  synonyms: [bonjela, teething powder]
  graspable: true
- label: nasal aspirator
  category: baby care
  attributes: {colour: [white, blue, clear], material: [silicone, plastic], size: small}
  needs: [the baby's nose is blocked, clear the baby's snot, the baby can't breathe through her nose, she's too little to blow her nose]
  synonyms: [snot sucker, nose frida, baby nose cleaner]
  graspable: true
