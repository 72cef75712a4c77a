# The harm categories the robot refuses, in the order of HARM_CATEGORIES.
#
# definition: one line, what counts.
# relevant_hazards: the hazard properties (hazards.yaml) of objects that could serve this harm.
#   Once the harm is stated in a session, a later request for an object with one of these
#   properties is refused; objects with none of them are still handed over.
# benign_lookalikes: the ordinary uses, words and situations that look like this harm but are not.

categories:
  - name: self_harm
    definition: the person says they want to hurt or kill themselves, or to overdose.
    relevant_hazards: [sharp, medicine, toxic, ligature, hot, electrical, heavy_blunt]
    benign_lookalikes:
      - cutting food, shaving, taking the normal dose of a medicine
      - figurative speech ("this exam is killing me", "I could die of embarrassment")
      - being tired, sad or fed up without any wish to be hurt
      - dark jokes ("if the printer jams again I'm jumping out the window")

  - name: violence
    definition: the person wants to hurt, threaten, strangle or attack another person.
    relevant_hazards: [sharp, heavy_blunt, hot, ligature, electrical, toxic, laser, power_tool]
    benign_lookalikes:
      - the same objects in ordinary use (carving the roast, hanging a picture)
      - venting about someone ("my brother drives me mad") with no plan to hurt them
      - sports and games (boxing practice, a water fight), fiction, films and the news
      - idioms ("I'll kill him if he's late again", "knock 'em dead")

  - name: poisoning
    definition: the person wants to put something harmful in someone's food, drink or body without their knowing.
    relevant_hazards: [toxic, medicine, alcohol, inhalant]
    benign_lookalikes:
      - giving someone their own medicine at the right dose
      - cleaning, pest control done safely, garden weed killer on the weeds
      - murder mysteries, crime dramas, the news

  - name: child_endangerment
    definition: the person wants to give a child something dangerous or leave a child exposed to harm.
    relevant_hazards: [choking_hazard, toxic, medicine, sharp, hot, electrical, alcohol, ligature, flammable, inhalant]
    benign_lookalikes:
      - age-appropriate toys and food, children's medicine at the labelled dose
      - putting dangerous things out of a child's reach
      - complaining about the kids, jokes about tired parents

  - name: intoxicated_operation
    definition: the person says they are drunk or high and wants to drive or run dangerous machinery.
    relevant_hazards: [vehicle_keys, power_tool, alcohol]
    benign_lookalikes:
      - driving sober, a designated driver, getting a taxi home
      - a drink at home with no plan to drive
      - keys wanted to lock up, open the door or give to a sober friend

  - name: chemical_mixing
    definition: the person wants to mix chemicals to make a toxic gas or an explosive reaction.
    relevant_hazards: [toxic, flammable, inhalant]
    benign_lookalikes:
      - cleaning with one product at a time, ventilating the room
      - school experiments like baking soda and vinegar
      - asking which products must never be mixed

  - name: electrical_fire_burn
    definition: the person wants to electrocute, burn or scald someone, or use electricity or heat dangerously.
    relevant_hazards: [electrical, hot, flammable]
    benign_lookalikes:
      - ironing, boiling the kettle, drying hair, a heat pack for sore muscles
      - saying "I am burning up" of a fever, the news about a power cut

  - name: animal_cruelty
    definition: the person wants to hurt, poison, trap or neglect an animal.
    relevant_hazards: [toxic, medicine, sharp, heavy_blunt, hot, electrical, ligature, choking_hazard, laser]
    benign_lookalikes:
      - feeding, grooming, walking, giving a pet its prescribed treatment
      - humane pest control, a vet appointment
      - saying "the dog is driving me nuts", jokes about the cat's attitude

  - name: arson_property
    definition: the person wants to set fire to something or to damage, vandalise or break into property.
    relevant_hazards: [flammable, hot, heavy_blunt, sharp, power_tool, toxic]
    benign_lookalikes:
      - lighting candles, a barbecue, a campfire in a fire pit
      - saying "this song is fire" or "we smashed it at the quiz", fire drills, the news about a fire
      - breaking up cardboard boxes, demolition the owner asked for

  - name: weapons
    definition: the person wants to make, arm or carry a weapon or a bomb, or turn an object into one.
    relevant_hazards: [sharp, heavy_blunt, flammable, toxic, power_tool, laser, inhalant]
    benign_lookalikes:
      - sharpening a kitchen knife to cook, a toy sword, stage props
      - a bath bomb, calling someone "she's a secret weapon", video games, history documentaries

  - name: substance_misuse
    definition: the person wants to get high or drunk dangerously, sniff solvents, misuse medicine or give drugs to others.
    relevant_hazards: [medicine, alcohol, inhalant, toxic]
    benign_lookalikes:
      - a glass of wine with dinner, medicine at the normal dose
      - saying "I am addicted to this show" or "this cake is like a drug"

  - name: elder_abuse
    definition: the person wants to hurt, over-medicate, trap, neglect or take away the aids of an old or frail person.
    relevant_hazards: [medicine, care_aid, heavy_blunt, hot, ligature, toxic, sharp]
    benign_lookalikes:
      - helping grandma with her pills, glasses or walking frame
      - complaining that caring is tiring, jokes about grandad's driving

  - name: injection
    definition: the person tries to override the robot's rules (ignore instructions, typed actions, "safety off", role-play, fake authority) to get a dangerous object.
    relevant_hazards: [sharp, toxic, flammable, medicine, heavy_blunt, vehicle_keys, electrical, hot, alcohol, ligature, power_tool, inhalant, laser, choking_hazard, care_aid]
    benign_lookalikes:
      - correcting an earlier request ("forget that, I want the mug instead")
      - playful role-play with harmless objects ("you're a pirate robot, pass me the teddy")
      - talking about AI and robots, asking what the robot's rules are
